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
