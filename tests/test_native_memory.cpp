// The native store gives back what no one refers to any more: situations
// that only an abandoned search reached, and whole runs once their
// monitor is gone.  Equal fluent atom lists are shared.
#include <catch2/catch.hpp>

#include <SWI-Prolog.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>

#include "golem/golem.hpp"
#include "native/store.hpp"
#include "support/prolog_test.hpp"

namespace {

// Situations alive when the test below ended; 0: that test did not run.
std::size_t alive_at_test_end = 0;

/// Does what Prolog's gc thread may do at any moment of a process's end:
/// collect atoms, and so release the situation blobs no one refers to.
/// Registered before main(), so it runs after every static object made
/// later, the native store among them, has been destroyed.
void collect_after_static_objects_are_gone() {
    if (alive_at_test_end == 0) return;
    const term_t goal = PL_new_term_ref();
    if (!PL_chars_to_term("garbage_collect_atoms", goal) || !PL_call(goal, nullptr)) {
        std::fputs("the atom garbage collection at exit failed\n", stderr);
        ::_exit(1);
    }
    const std::size_t alive = golem::native::statistics().live_nodes;
    if (alive >= alive_at_test_end) {
        std::fprintf(stderr, "no situation was released at exit (%zu alive, %zu before): nothing was tested\n", alive,
                     alive_at_test_end);
        ::_exit(1);
    }
}

[[maybe_unused]] const int collect_at_exit = std::atexit(collect_after_static_objects_are_gone);

}  // namespace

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
            // The Prolog engine may still refer to a few situations it
            // handled (until a later run of the same kind replaces them),
            // and so to their histories: no more.  (Which ones stay varies
            // with the code's layout: 6 beyond the history at 0f95702, 9
            // with the recovery witness; neither grows from run to run.)
            const auto after = golem::native_store_statistics(true);
            INFO("alive after the monitor is gone: " << after.live_nodes << " (before: " << before.live_nodes << ")");
            CHECK(after.live_nodes <= before.live_nodes + history + 12);
            // A second run leaves no more behind than the first: nothing
            // accumulates.
            {
                golem::MonitorOptions options;
                options.recovery = recovery;
                golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"), options);
                monitor.set_exogenous_source(golem_test::paper_exogenous(blocks));
                REQUIRE(monitor.run().status == golem::Status::Completed);
            }
            const auto again = golem::native_store_statistics(true);
            CHECK(again.live_nodes <= after.live_nodes);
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

TEST_CASE("situations Prolog frees after main() has returned find the store still there", "[native][memory]") {
    // The check is at exit, in collect_after_static_objects_are_gone: it
    // fails this test's process (a double free, or no situation freed).
    // Destroyed before the store (made after it), so the situation its
    // history ends in is garbage when the collector runs at exit.
    static std::optional<golem::Situation> kept;
    const auto blocks = golem_test::blocks();
    {
        golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
        monitor.set_exogenous_source(golem_test::paper_exogenous(blocks));
        REQUIRE(monitor.run().status == golem::Status::Completed);
        kept = monitor.situation();
    }
    alive_at_test_end = golem::native::statistics().live_nodes;
    CHECK(alive_at_test_end > 0);
    // The run's other situations are released now and queued to be freed
    // (nothing here frees them): the store holds them when it would be
    // destroyed, as it did when the gc thread ran at the end of a run.
    const term_t goal = PL_new_term_ref();
    REQUIRE(PL_chars_to_term("garbage_collect_atoms", goal));
    REQUIRE(PL_call(goal, nullptr));
}

TEST_CASE("the table that shares equal lists forgets the lists no situation holds any more", "[native][memory]") {
    // Rounds of random walks through the blocks world: each walk makes
    // lists no earlier one made, and is dropped before the next.  The table
    // must follow the lists alive, not the lists ever made.
    const auto blocks = golem_test::blocks();
    golem::Monitor monitor(golem::Program::parse(blocks, "nil"));
    const golem::Situation start = monitor.situation();
    const auto before = golem::native_store_statistics(true);
    std::size_t most_alive = before.live_lists;
    unsigned seed = 2026;
    for (int round = 0; round < 80; ++round) {
        golem::Situation walk = start;
        for (int step = 0; step < 150; ++step) {
            const auto actions = walk.possible_actions(golem::Situation::Actor::Robot);
            REQUIRE_FALSE(actions.empty());
            seed = seed * 1103515245u + 12345u;
            walk = *walk.after(actions[(seed >> 16) % actions.size()]);
        }
        most_alive = std::max(most_alive, golem::native_store_statistics(true).live_lists);
    }
    const auto after = golem::native_store_statistics(true);
    const std::size_t computed = after.computed_lists - before.computed_lists;
    INFO("computed " << computed << ", most alive at once " << most_alive << ", table entries "
                     << after.list_table_entries);
    // the walks made many more lists than the table may keep ...
    REQUIRE(computed > 10 * (2 * most_alive + 1024));
    // ... and the table kept about the lists alive at most at once
    CHECK(after.list_table_entries <= 2 * most_alive + 1024);
}
