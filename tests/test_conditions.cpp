// holds/3: the connectives, fluents without their situation argument,
// defined fluents and situation-independent predicates.
#include <catch2/catch.hpp>

#include "support/prolog_test.hpp"

using golem_test::solutions;

namespace {
const char* const kTwoItems = "do(put(x2),do(put(x1),s0))";
bool holds(const std::string& condition, const std::string& situation = kTwoItems) {
    return !solutions(golem_test::toy(), "yes", "once(holds(" + condition + ", " + situation + ", Ctx))").empty();
}
}  // namespace

TEST_CASE("a fluent holds as its successor-state axiom says", "[holds]") {
    CHECK(holds("has(x1)"));
    CHECK_FALSE(holds("has(x3)"));
    CHECK(holds("count(0)"));
    CHECK_FALSE(holds("has(x1)", "s0"));
}

TEST_CASE("the connectives", "[holds]") {
    CHECK(holds("has(x1) & has(x2)"));
    CHECK_FALSE(holds("has(x1) & has(x3)"));
    CHECK(holds("has(x3) v has(x2)"));
    CHECK_FALSE(holds("has(x3) v count(1)"));
    CHECK(holds("neg(has(x3))"));
    CHECK_FALSE(holds("neg(has(x1))"));
    CHECK(holds("has(x3) => count(5)"));
    CHECK(holds("has(x1) => has(x2)"));
    CHECK_FALSE(holds("has(x1) => has(x3)"));
    CHECK(holds("has(x1) <=> has(x2)"));
    CHECK(holds("has(x3) <=> count(1)"));
    CHECK_FALSE(holds("has(x1) <=> has(x3)"));
}

TEST_CASE("some and all range over what the domain's clauses give", "[holds]") {
    CHECK(holds("some(x, has(x))"));
    CHECK_FALSE(holds("some(x, has(x))", "s0"));
    CHECK_FALSE(holds("all(x, item(x) => has(x))"));
    CHECK(holds("all(x, item(x) => has(x))", "do(put(x3)," + std::string(kTwoItems) + ")"));
    CHECK(holds("all(x, has(x) => item(x))"));
}

TEST_CASE("defined fluents and situation-independent predicates", "[holds]") {
    CHECK(holds("item(x3)"));
    CHECK_FALSE(holds("all_down"));
    CHECK(holds("all_down", "do(put(x3)," + std::string(kTwoItems) + ")"));
    CHECK(holds("x1 \\= x2"));
}

TEST_CASE("free variables are bound in the order the axioms produce them", "[holds]") {
    const auto toy = golem_test::toy();
    // has/2's axiom gives the newest item first
    CHECK_TERMS(toy, solutions(toy, "X", "holds(has(X), " + std::string(kTwoItems) + ", Ctx)"), {"x2", "x1"});
    CHECK_TERMS(toy, solutions(toy, "X", "holds(item(X) & neg(has(X)), " + std::string(kTwoItems) + ", Ctx)"),
                {"x3"});
}
