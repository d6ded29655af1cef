// Each error type of the API on a bad input, with a message to act on.
#include <catch2/catch.hpp>

#include <memory>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

TEST_CASE("every golem error is a std::exception and a golem::Error", "[errors]") {
    const auto blocks = golem_test::blocks();
    CHECK_THROWS_AS(golem::Domain::load("/no/such/file.pl"), golem::Error);
    CHECK_THROWS_AS(golem::Program::parse(blocks, "fly(r1)"), std::exception);
}

TEST_CASE("LoadError names the file and line", "[errors]") {
    try {
        golem::Domain::load(golem_test::source_path("tests/domains/bad/syntax_error.pl"));
        FAIL("no LoadError");
    } catch (const golem::LoadError& e) {
        CHECK(e.line() == 3);
        CHECK(std::string(e.what()).find("syntax_error.pl:3") != std::string::npos);
    }
}

TEST_CASE("ProgramError says what is wrong with a program", "[errors]") {
    const auto blocks = golem_test::blocks();
    try {
        golem::Program::parse(blocks, "move(r1)");
        FAIL("no ProgramError");
    } catch (const golem::ProgramError& e) {
        CHECK(std::string(e.what()).find("wrong number of arguments") != std::string::npos);
    }
}

TEST_CASE("ExogenousError for a bad exogenous program, file line included", "[errors]") {
    const auto blocks = golem_test::blocks();
    CHECK_THROWS_AS(golem::Program::parse_exogenous(blocks, "tower"), golem::ExogenousError);
    try {
        golem::ScriptedExogenous::from_file(blocks, golem_test::source_path("tests/data/unknown_action_line4.exo"));
        FAIL("no ExogenousError");
    } catch (const golem::ExogenousError& e) {
        CHECK(e.line() == 4);
        CHECK(std::string(e.what()).find("fly(r1)") != std::string::npos);
    }
    CHECK_THROWS_AS(golem::ScriptedExogenous::from_file(blocks, "/no/such.exo"), golem::ExogenousError);
}

TEST_CASE("PrologError carries Prolog's message when a domain axiom raises during a run", "[errors]") {
    const auto broken = golem::Domain::load(golem_test::source_path("tests/domains/raising_poss.pl"));
    golem::Monitor monitor(golem::Program::parse(broken, "a"));
    try {
        monitor.run();
        FAIL("no PrologError");
    } catch (const golem::PrologError& e) {
        CHECK(std::string(e.what()).find("foo/0") != std::string::npos);
    }
    CHECK(monitor.status() == golem::Status::Failed);
    // the engine is still usable afterwards
    const auto blocks = golem_test::blocks();
    CHECK(golem::Monitor(golem::Program::parse(blocks, "tower : ?(goal)")).run().status == golem::Status::Completed);
}

TEST_CASE("UsageError for misuse of the API", "[errors]") {
    const auto blocks = golem_test::blocks();
    CHECK_THROWS_AS(golem::Monitor(golem::Program::no_op(blocks)), golem::UsageError);
    CHECK_THROWS_AS(golem::Program::sequence(blocks, {golem::Program::parse(blocks, "tower")}), golem::UsageError);
}
