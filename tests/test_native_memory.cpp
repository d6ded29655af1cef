// The native store gives back what no one refers to any more: situations
// that only an abandoned search reached, and whole runs once their
// monitor is gone.  Equal fluent atom lists are shared.
#include <catch2/catch.hpp>

#include <memory>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

TEST_CASE("situations only a search reached are reclaimed", "[native][memory]") {
    const auto blocks = golem_test::blocks();
    // The listing's recovery makes a situation for every sequence it
    // tries; fast recovery makes few (it fails most worlds before making
    // their situations) but keeps the worlds it expanded until it ends.
    for (const golem::Recovery recovery : {golem::Recovery::Reference, golem::Recovery::Fast}) {
        DYNAMIC_SECTION("recovery " << golem::to_string(recovery)) {
            const auto before = golem::native_store_statistics(true);
            std::size_t history = 0;
            {
                golem::MonitorOptions options;
                options.recovery = recovery;
                golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"), options);
                monitor.set_exogenous_source(golem_test::paper_exogenous(blocks));
                REQUIRE(monitor.run().status == golem::Status::Completed);
                history = monitor.situation().actions().size();
                const auto during = golem::native_store_statistics(true);
                const std::size_t made = during.created_nodes - before.created_nodes;
                // (signed: the collector may also reclaim situations an earlier
                // section left alive, so fewer may be alive than before)
                const auto alive = static_cast<long long>(during.live_nodes) - static_cast<long long>(before.live_nodes);
                INFO("made " << made << ", alive " << alive);
                // the lookahead and recovery searched situations ...
                CHECK(made > (recovery == golem::Recovery::Reference ? 20 : 2) * history);
                // ... and only the history (and a few the last steps refer to) is alive
                CHECK(alive <= static_cast<long long>(4 * history));
            }
            // The Prolog engine may still refer to the last few situations it
            // handled (until later work replaces them), and so to their
            // histories: no more.
            const auto after = golem::native_store_statistics(true);
            INFO("alive after the monitor is gone: " << after.live_nodes << " (before: " << before.live_nodes << ")");
            CHECK(after.live_nodes <= before.live_nodes + history + 8);
        }
    }
}

TEST_CASE("equal fluent atom lists are shared between situations", "[native][memory]") {
    const auto blocks = golem_test::blocks();
    golem::Monitor monitor(golem::Program::parse(blocks, "nil"));
    const auto before = golem::native_store_statistics(true);
    // r1 onto r2 and back: the state comes back, lists are the same
    golem::Situation s = monitor.situation();
    const auto actions = s.possible_actions(golem::Situation::Actor::Robot);
    golem::Situation there = s;
    for (int i = 0; i < 50; ++i) {
        there = *there.after(golem::Program::parse(blocks, "move(r1,r2)").term());
        CHECK(there.holds("on(r1,r2)"));
        there = *there.after(golem::Program::parse(blocks, "moveToTable(r1)").term());
        CHECK(there.holds("clear(r2)"));
    }
    const auto stats = golem::native_store_statistics(true);
    const std::size_t computed = stats.computed_lists - before.computed_lists;
    const std::size_t alive = stats.live_lists - before.live_lists;
    INFO("computed " << computed << ", alive " << alive);
    // 100 situations, 2 world states (in a few orders of their atoms)
    CHECK(computed >= 100);
    CHECK(alive <= 12);
    CHECK(there.actions().size() == 100);
    CHECK_FALSE(actions.empty());
}
