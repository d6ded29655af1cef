// Programs built in C++ are the programs written in the paper's syntax.
#include <catch2/catch.hpp>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace b = golem::build;

TEST_CASE("a program built in C++ equals the same program read from text", "[build]") {
    const auto blocks = golem_test::blocks();
    const golem::Program built = b::program(
        blocks,
        b::seq({b::pi("b0", b::seq({b::test(b::all_of({b::atom("e", {"b0"}), b::atom("ontable", {"b0"}),
                                                       b::atom("clear", {"b0"})})),
                                     b::pi("b1", b::seq({b::test(b::atom("m", {"b1"})), b::action("move", {"b1", "b0"})}))})),
                b::test(b::atom("goal"))}));
    CHECK_TERM(blocks, built.to_string(),
               "pi(b0, ?(e(b0) & ontable(b0) & clear(b0)) : pi(b1, ?(m(b1)) : move(b1, b0))) : ?(goal)");
    CHECK(built == golem::Program::parse(blocks, "pi(b0, ?(e(b0) & ontable(b0) & clear(b0)) : pi(b1, ?(m(b1)) : move(b1, b0))) : ?(goal)"));
}

TEST_CASE("every construct and connective can be built", "[build]") {
    const auto toy = golem_test::toy();
    const golem::Program p = b::program(
        toy, b::seq({b::choice({b::call("either"), b::nil()}),
                     b::if_then_else(b::implies(b::atom("has", {"x1"}), b::neg(b::atom("count", {3}))),
                                     b::action("a"), b::star(b::action("b"))),
                     b::while_loop(b::any_of({b::atom("count", {0}), b::iff(b::atom("all_down"), b::atom("has", {"x2"}))}),
                                   b::action("a")),
                     b::test(b::some("x", b::all("y", b::implies(b::atom("item", {"y"}), b::atom("has", {"y"})))))}));
    CHECK_TERM(toy, p.to_string(),
               "(either | nil) : if((has(x1) => neg(count(3))), a, star(b)) : "
               "while((count(0) v (all_down <=> has(x2))), a) : ?(some(x, all(y, (item(y) => has(y)))))");
}

TEST_CASE("ConGolog's constructs and search can be built", "[build][congolog]") {
    const auto toy = golem_test::toy();
    const golem::Program p = b::program(
        toy, b::conc(b::pconc(b::iconc(b::action("a")), b::search(b::seq({b::action("put", {"x1"}), b::action("b")}))),
                     b::prioritized_interrupts({b::interrupt(b::atom("count", {1}), b::action("b")),
                                                b::interrupt("x", b::atom("has", {"x"}), b::action("put", {"x"})),
                                                b::interrupt(b::atom("true"), b::action("a"))})));
    CHECK(p == golem::Program::parse(toy, "conc(pconc(iconc(a), search(put(x1) : b)), "
                                          "prioritized_interrupts([interrupt(count(1), b), "
                                          "interrupt(x, has(x), put(x)), interrupt(true, a)]))"));
    CHECK_THROWS_AS(b::program(toy, b::prioritized_interrupts({b::action("fly")})), golem::ProgramError);
}

TEST_CASE("atoms that need quotes are quoted", "[build]") {
    const auto toy = golem_test::toy();
    // a ground action must be one the domain declares: 'Big Box' is no item of the toy domain
    CHECK_THROWS_WITH(b::program(toy, b::action("put", {"Big Box"})),
                      Catch::Contains("put('Big Box') is not one of the domain's primitive actions"));
    CHECK(b::action("put", {"Big Box"}).text() == "put('Big Box')");
    CHECK(b::action("put", {"it's"}).text() == "put('it\\'s')");
    CHECK(b::atom("count", {-2}).text() == "count(-2)");
}
