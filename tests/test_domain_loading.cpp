// Loading domain files: the blocks world loads cleanly; every bad file
// is a LoadError naming the file and line; domains do not see each other.
#include <catch2/catch.hpp>

#include "golem/error.hpp"
#include "golem/program.hpp"
#include "support/prolog_test.hpp"


TEST_CASE("the blocks world loads without warnings and declares its default program", "[domain]") {
    const auto blocks = golem_test::blocks();
    CHECK(blocks.warnings().empty());
    const auto program = blocks.default_program();
    REQUIRE(program);
    CHECK_TERM(blocks, program->to_string(), "tower : ?(goal)");
}

TEST_CASE("loading the same file twice gives the same domain", "[domain]") {
    CHECK(golem_test::blocks() == golem_test::blocks());
    CHECK(golem_test::blocks() != golem_test::toy());
}

TEST_CASE("a missing domain file is a LoadError naming it", "[domain][errors]") {
    const auto e = golem_test::load_error("tests/domains/bad/does_not_exist.pl");
    CHECK(e.file().find("does_not_exist.pl") != std::string::npos);
    CHECK(e.problem() == "no such domain file");
}

TEST_CASE("a syntax error is a LoadError with its file and line", "[domain][errors]") {
    const auto e = golem_test::load_error("tests/domains/bad/syntax_error.pl");
    CHECK(e.file().find("syntax_error.pl") != std::string::npos);
    CHECK(e.line() == 3);
    CHECK(e.problem().find("Syntax error") != std::string::npos);
    CHECK(std::string(e.what()).find("syntax_error.pl:3:") != std::string::npos);
}

TEST_CASE("a directive that raises is a LoadError with its line", "[domain][errors]") {
    const auto e = golem_test::load_error("tests/domains/bad/raising_directive.pl");
    CHECK(e.line() == 3);
    CHECK(e.problem().find("op/3") != std::string::npos);
}

TEST_CASE("a domain without primitive actions is a LoadError", "[domain][errors]") {
    const auto e = golem_test::load_error("tests/domains/bad/no_actions.pl");
    CHECK(e.problem().find("no primitive actions") != std::string::npos);
}

TEST_CASE("a procedure body with an unknown action is a LoadError at the procedure", "[domain][errors]") {
    const auto e = golem_test::load_error("tests/domains/bad/unknown_action_in_proc.pl");
    CHECK(e.line() == 4);
    CHECK(e.problem().find("procedure p/0") != std::string::npos);
    CHECK(e.problem().find("b") != std::string::npos);
}

TEST_CASE("a fluent declared without axioms is a LoadError", "[domain][errors]") {
    const auto e = golem_test::load_error("tests/domains/bad/fluent_without_axioms.pl");
    CHECK(e.problem().find("on/3") != std::string::npos);
}

TEST_CASE("two domains in one process do not see each other", "[domain]") {
    const auto blocks = golem_test::blocks();
    const auto toy = golem_test::toy();
    CHECK_NOTHROW(golem::Program::parse(blocks, "moveToTable(r1)"));
    CHECK_THROWS_AS(golem::Program::parse(toy, "moveToTable(r1)"), golem::ProgramError);
    CHECK_NOTHROW(golem::Program::parse(toy, "put(x1)"));
    CHECK_THROWS_AS(golem::Program::parse(blocks, "put(x1)"), golem::ProgramError);
    CHECK_THROWS_AS(golem::Program::parse(blocks, "?(item(x1))"), golem::ProgramError);
}
