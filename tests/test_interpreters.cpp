// The brave and cautious on-line interpreters of Section 3 on the blocks
// world (footnote 10): brave commits to makeParis and dead-ends for lack
// of a "p"; cautious looks ahead and builds "rome".
#include <catch2/catch.hpp>

#include "golem/monitor.hpp"
#include "support/prolog_test.hpp"

using golem_test::solutions;

TEST_CASE("the brave interpreter commits to makeParis and reaches a dead end", "[online]") {
    const auto blocks = golem_test::blocks();
    CHECK(solutions(blocks, "S", "online(tower : ?(goal), s0, S, Ctx)", "[mode(brave)]").empty());

    golem::MonitorOptions options;
    options.mode = golem::Mode::Brave;
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"), options);
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::Stuck);
    // s1 is the base; i1, r1 and a1 go on it; there is no p to finish "paris"
    CHECK_TERMS(blocks, golem_test::texts(outcome.situation.actions()), {"move(i1,s1)", "move(r1,i1)", "move(a1,r1)"});
    CHECK_TERM(blocks, outcome.program.to_string(), "(nil : pi(b4, ?(p(b4)) : move(b4, a1))) : ?(goal)");
}

TEST_CASE("the cautious interpreter looks ahead and builds rome", "[online]") {
    const auto blocks = golem_test::blocks();
    CHECK_TERMS(blocks, solutions(blocks, "S", "online(tower : ?(goal), s0, S, Ctx)", "[mode(cautious)]"),
                {"do(move(r1,o1),do(move(o1,m1),do(move(m1,e1),s0)))"});

    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::Completed);
    CHECK_TERMS(blocks, golem_test::texts(outcome.situation.actions()), {"move(m1,e1)", "move(o1,m1)", "move(r1,o1)"});
    CHECK(outcome.situation.holds("spellsRome"));
    CHECK_FALSE(outcome.situation.holds("spellsParis"));
}

TEST_CASE("off-line tower has only terminating executions that spell rome", "[offline]") {
    const auto blocks = golem_test::blocks();
    const auto ends = solutions(blocks, "S", "offline(tower : ?(goal), s0, S, Ctx)");
    // e1 is the only e; 2 m's, 3 o's and 2 r's: 12 towers
    CHECK(ends.size() == 12);
    CHECK_TERM(blocks, ends.front(), "do(move(r1,o1),do(move(o1,m1),do(move(m1,e1),s0)))");
}
