// Term's structural accessors: an executor dispatches on an action by
// its name and arguments, without parsing its text.
#include <catch2/catch.hpp>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

TEST_CASE("an action's name, arity and arguments are read from its term", "[term]") {
    const auto blocks = golem_test::blocks();
    golem::Monitor monitor(golem::Program::parse(blocks, "move(r1, o2) : ?(true)"));
    const golem::StepResult r = monitor.step();
    REQUIRE(r.step);
    REQUIRE(r.step->action);
    const golem::Term& action = *r.step->action;
    CHECK(action.kind() == golem::Term::Kind::Compound);
    CHECK(action.name() == "move");
    CHECK(action.arity() == 2);
    const auto args = action.arguments();
    REQUIRE(args.size() == 2);
    CHECK(args[0].kind() == golem::Term::Kind::Atom);
    CHECK(args[0].name() == "r1");
    CHECK(args[1].text() == std::optional<std::string>("o2"));
    CHECK_FALSE(args[0].integer());
    // the situation's actions are terms too
    const auto history = r.step->situation.actions();
    REQUIRE(history.size() == 1);
    CHECK(history[0] == action);
}

TEST_CASE("numbers, atoms, compounds and variables are told apart", "[term]") {
    const auto toy = golem_test::toy();
    // a program's term: pi(x, put(x)) : ?(count(3))
    const golem::Term program = golem::Program::parse(toy, "pi(x, put(x)) : ?(count(-3))").term();
    CHECK(program.name() == ":");
    const auto parts = program.arguments();
    REQUIRE(parts.size() == 2);
    CHECK(parts[0].name() == "pi");
    const golem::Term count = parts[1].arguments().at(0);
    CHECK(count.name() == "count");
    const golem::Term minus_three = count.arguments().at(0);
    CHECK(minus_three.kind() == golem::Term::Kind::Integer);
    CHECK(minus_three.integer() == -3LL);
    CHECK(minus_three.number() == -3.0);
    CHECK(minus_three.name().empty());
    CHECK(minus_three.arity() == 0);
    CHECK(minus_three.arguments().empty());
    const golem::Term nil;
    CHECK(nil.kind() == golem::Term::Kind::Atom);
    CHECK(nil.name() == "nil");
}

TEST_CASE("exogenous programs are built in C++ as robot programs are", "[term][build]") {
    namespace b = golem::build;
    const auto blocks = golem_test::blocks();
    const golem::Program exo =
        b::exogenous_program(blocks, b::seq({b::action("move", {"n", "m1"}), b::action("move", {"f", "n"})}));
    CHECK(exo.role() == golem::ProgramRole::Exogenous);
    CHECK(exo == golem::Program::parse_exogenous(blocks, "move(n, m1) : move(f, n)"));
    CHECK_THROWS_AS(b::exogenous_program(blocks, b::action("fly", {"n"})), golem::ExogenousError);
    // a construct of the table by name
    const golem::Program looped = b::program(blocks, b::construct("star", {b::action("moveToTable", {"n"})}));
    CHECK(looped == golem::Program::parse(blocks, "star(moveToTable(n))"));
}
