// Each Trans and Final axiom of Section 2.1 (and procedures, if, while)
// on small programs of the toy domain.
#include <catch2/catch.hpp>

#include "support/prolog_test.hpp"

using golem_test::solutions;

namespace {
std::vector<std::string> transitions(const std::string& program, const std::string& situation = "s0") {
    return solutions(golem_test::toy(), "P1-S1", "trans(" + program + ", " + situation + ", P1, S1, Ctx)");
}
bool is_final(const std::string& program, const std::string& situation = "s0") {
    return !solutions(golem_test::toy(), "yes", "once(final(" + program + ", " + situation + ", Ctx))").empty();
}
}  // namespace

TEST_CASE("nil has no transition and is final", "[trans]") {
    CHECK(transitions("nil").empty());
    CHECK(is_final("nil"));
}

TEST_CASE("a primitive action steps to nil in do(a S) when possible", "[trans]") {
    const auto toy = golem_test::toy();
    CHECK_TERMS(toy, transitions("a"), {"nil-do(a,s0)"});
    CHECK_FALSE(is_final("a"));
    // b needs a positive counter
    CHECK(transitions("b").empty());
    CHECK_TERMS(toy, transitions("b", "do(a,s0)"), {"nil-do(b,do(a,s0))"});
}

TEST_CASE("a test steps to nil without changing the situation when it holds", "[trans]") {
    const auto toy = golem_test::toy();
    CHECK_TERMS(toy, transitions("?(count(0))"), {"nil-s0"});
    CHECK(transitions("?(count(1))").empty());
    CHECK_TERMS(toy, transitions("?(count(1))", "do(a,s0)"), {"nil-do(a,s0)"});
    CHECK_FALSE(is_final("?(count(0))"));
}

TEST_CASE("a sequence steps in its first part or in its second once the first is final", "[trans]") {
    const auto toy = golem_test::toy();
    CHECK_TERMS(toy, transitions("a : b"), {"(nil : b)-do(a,s0)"});
    CHECK_TERMS(toy, transitions("nil : a"), {"nil-do(a,s0)"});
    // star(a) is final, so both continuing it and moving on are steps
    CHECK_TERMS(toy, transitions("star(a) : put(x1)"),
                {"((nil : star(a)) : put(x1))-do(a,s0)", "nil-do(put(x1),s0)"});
    CHECK(is_final("nil : star(a)"));
    CHECK_FALSE(is_final("nil : a"));
}

TEST_CASE("a choice steps as either branch with the first branch first", "[trans]") {
    const auto toy = golem_test::toy();
    CHECK_TERMS(toy, transitions("(put(x2) | a)"), {"nil-do(put(x2),s0)", "nil-do(a,s0)"});
    CHECK(is_final("(a | nil)"));
    CHECK_FALSE(is_final("(a | b)"));
}

TEST_CASE("pi substitutes each value for its variable", "[trans]") {
    const auto toy = golem_test::toy();
    // the values are those the domain's clauses give, in their order
    CHECK_TERMS(toy, transitions("pi(x, ?(item(x)) : put(x))"),
                {"(nil : put(x1))-s0", "(nil : put(x2))-s0", "(nil : put(x3))-s0"});
    // a free action argument is enumerated by primitive_action/1
    CHECK_TERMS(toy, transitions("pi(x, put(x))", "do(put(x1),s0)"),
                {"nil-do(put(x2),do(put(x1),s0))", "nil-do(put(x3),do(put(x1),s0))"});
    CHECK(is_final("pi(x, star(put(x)))"));
    CHECK_FALSE(is_final("pi(x, ?(item(x)))"));
}

TEST_CASE("pi leaves a nested pi of the same name alone", "[trans]") {
    const auto toy = golem_test::toy();
    CHECK_TERMS(toy, solutions(toy, "P", "substitute(x, v, (put(x) : pi(x, put(x))), P)"),
                {"put(v) : pi(x, put(x))"});
}

TEST_CASE("star repeats its body zero or more times", "[trans]") {
    const auto toy = golem_test::toy();
    CHECK(is_final("star(a)"));
    CHECK_TERMS(toy, transitions("star(a)"), {"(nil : star(a))-do(a,s0)"});
    CHECK_TERMS(toy, transitions("star(b)"), {});
}

TEST_CASE("if steps in the branch its condition selects without a step of its own", "[trans]") {
    const auto toy = golem_test::toy();
    CHECK_TERMS(toy, transitions("if(count(0), a, put(x1))"), {"nil-do(a,s0)"});
    CHECK_TERMS(toy, transitions("if(count(0), a, put(x1))", "do(a,s0)"), {"nil-do(put(x1),do(a,s0))"});
    CHECK(is_final("if(count(0), nil, a)"));
    CHECK_FALSE(is_final("if(count(1), nil, a)"));
}

TEST_CASE("while steps in its body while its condition holds and is final when it does not", "[trans]") {
    const auto toy = golem_test::toy();
    CHECK_TERMS(toy, transitions("while(count(0), a)"), {"(nil : while(count(0), a))-do(a,s0)"});
    CHECK(transitions("while(count(0), a)", "do(a,s0)").empty());
    CHECK(is_final("while(count(0), a)", "do(a,s0)"));
    CHECK_FALSE(is_final("while(count(0), a)"));
    // the condition is asked afresh each time: it binds nothing
    CHECK_TERMS(toy, transitions("while(some(n, count(n) & n < 2), a)", "do(a,s0)"),
                {"(nil : while(some(n, count(n) & n < 2), a))-do(a,do(a,s0))"});
}

TEST_CASE("a procedure call steps as its body with the actual parameters", "[trans]") {
    const auto toy = golem_test::toy();
    CHECK_TERMS(toy, transitions("put_two(x1, x3)"), {"(nil : put(x3))-do(put(x1),s0)"});
    CHECK_TERMS(toy, transitions("either"), {"nil-do(put(x1),s0)", "nil-do(put(x2),s0)"});
    CHECK_TERMS(toy, transitions("raise_to(1)"), {"(nil : while(neg(count(1)), a))-do(a,s0)"});
    CHECK(is_final("raise_to(0)"));
    CHECK_FALSE(is_final("raise_to(1)"));
}

TEST_CASE("offline (Do) finds the terminating situations in depth-first order", "[offline]") {
    const auto toy = golem_test::toy();
    CHECK_TERMS(toy, solutions(toy, "S", "offline(put(x1) : put(x2) : ?(has(x1) & has(x2)), s0, S, Ctx)"),
                {"do(put(x2),do(put(x1),s0))"});
    CHECK_TERMS(toy, solutions(toy, "S", "offline(raise_to(2), s0, S, Ctx)"), {"do(a,do(a,s0))"});
    CHECK_TERMS(toy, solutions(toy, "S", "offline((put(x1) | a) : ?(count(1)), s0, S, Ctx)"), {"do(a,s0)"});
    CHECK(solutions(toy, "S", "offline(b, s0, S, Ctx)").empty());
}
