// InteractiveExogenous: the paper's prompt on any pair of streams.
#include <catch2/catch.hpp>

#include <memory>
#include <sstream>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

TEST_CASE("the prompt reads one exogenous program per line and refuses bad ones", "[interactive]") {
    const auto blocks = golem_test::blocks();
    std::istringstream in("move(f,e1).\n\nteleport(f)\nnoOp\n");
    std::ostringstream out;
    golem::InteractiveExogenous prompt(in, out);
    golem::Monitor probe(golem::Program::parse(blocks, "nil"));
    CHECK_TERM(blocks, prompt.next(blocks, probe.situation(), 1).to_string(), "move(f,e1)");
    // the blank line is skipped and the unknown action refused; then noOp
    CHECK(prompt.next(blocks, probe.situation(), 2).is_no_op());
    // end of input: nothing more happens
    CHECK(prompt.next(blocks, probe.situation(), 3).is_no_op());
    const std::string shown = out.str();
    CHECK(shown.find(">Enter: an exogenous program or noOp if none occurs.") == 0);
    CHECK(shown.find("Refused: unknown exogenous action: teleport(f)") != std::string::npos);
    CHECK(prompt.shows_input());
}

TEST_CASE("a program that could not have happened is asked for again, and the prompt says why", "[interactive]") {
    const auto blocks = golem_test::blocks();
    // moveToTable(f): f is on the table already (every block is, in s0)
    std::istringstream in("moveToTable(f)\nmove(f,e1)\n");
    std::ostringstream out;
    golem::InteractiveExogenous prompt(in, out);
    golem::Monitor probe(golem::Program::parse(blocks, "nil"));
    CHECK_TERM(blocks, prompt.next(blocks, probe.situation(), 1).to_string(), "move(f,e1)");
    const std::string shown = out.str();
    CHECK_THAT(shown, Catch::Contains("Refused: moveToTable(f) is not possible: ontable(f) holds; the model is left "
                                      "as it was. What did happen?\n>Enter: an exogenous program"));
}

TEST_CASE("why_impossible says why an exogenous program cannot happen, and nothing when it can", "[interactive]") {
    const auto blocks = golem_test::blocks();
    golem::Monitor probe(golem::Program::parse(blocks, "nil"));
    const auto s0 = probe.situation();
    CHECK_FALSE(s0.why_impossible(golem::Program::parse_exogenous(blocks, "move(f,e1) : move(n,f)")));
    const auto why = s0.why_impossible(golem::Program::parse_exogenous(blocks, "move(f,e1) : move(e1,n)"));
    REQUIRE(why);
    CHECK(*why == "move(e1,n) is not possible: clear(e1) does not hold");  // f is on e1 by then
}
