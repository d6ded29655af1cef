// QueueExogenous: thread-safe pushes, drained at each monitor call as one
// exogenous program; the Section 5.2 trace with the disturbances pushed
// from another thread.
#include <catch2/catch.hpp>

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

TEST_CASE("a queue gives everything pushed since the last call as one program", "[queue]") {
    const auto blocks = golem_test::blocks();
    golem::QueueExogenous queue;
    golem::Monitor probe(golem::Program::parse(blocks, "nil"));
    CHECK(queue.next(blocks, probe.situation(), 1).is_no_op());
    queue.push(blocks, "move(n,m1)");
    queue.push(blocks, "noOp");
    queue.push(blocks, "move(f,n) : move(i2,o3)");
    CHECK(queue.pending() == 3);
    CHECK_TERM(blocks, queue.next(blocks, probe.situation(), 1).to_string(), "move(n,m1) : move(f,n) : move(i2,o3)");
    CHECK(queue.pending() == 0);
    CHECK(queue.next(blocks, probe.situation(), 2).is_no_op());
}

TEST_CASE("a bad push is refused and adds nothing", "[queue][errors]") {
    const auto blocks = golem_test::blocks();
    golem::QueueExogenous queue;
    CHECK_THROWS_AS(queue.push(blocks, "move(n,"), golem::ExogenousError);
    CHECK_THROWS_AS(queue.push(blocks, "teleport(n)"), golem::ExogenousError);
    CHECK(queue.pending() == 0);
}

TEST_CASE("Section 5.2 trace with the disturbances pushed from a sensor thread", "[queue][paper]") {
    const auto blocks = golem_test::blocks();
    const std::vector<std::string> disturbances{"move(n,m1) : move(f,n) : move(i2,o3)", "move(i1,o1) : move(r2,o2)",
                                                "noOp", "noOp", "move(a1,o2) : move(r1,a1) : move(r2,r1)"};
    auto queue = std::make_shared<golem::QueueExogenous>();
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
    monitor.set_exogenous_source(queue);

    // The sensor thread reports disturbance k while the monitor waits
    // before step k.
    std::mutex mutex;
    std::condition_variable changed;
    std::size_t wanted = 0;
    std::size_t pushed = 0;
    std::thread sensor([&] {
        for (std::size_t k = 1; k <= disturbances.size(); ++k) {
            std::unique_lock<std::mutex> lock(mutex);
            changed.wait(lock, [&] { return wanted >= k; });
            queue->push(blocks, disturbances[k - 1]);
            pushed = k;
            changed.notify_all();
        }
    });
    std::vector<std::vector<std::string>> plans;
    golem::StepResult r;
    for (std::size_t k = 1;; ++k) {
        if (k <= disturbances.size()) {
            std::unique_lock<std::mutex> lock(mutex);
            wanted = k;
            changed.notify_all();
            changed.wait(lock, [&] { return pushed >= k; });
        }
        r = monitor.step();
        if (r.exogenous && !r.exogenous->plan.empty()) {
            plans.emplace_back();
            for (const auto& a : r.exogenous->plan) plans.back().push_back(a.to_string());
        }
        if (r.status != golem::Status::Running) break;
    }
    sensor.join();
    CHECK(r.status == golem::Status::Completed);
    REQUIRE(plans.size() == 2);
    CHECK_TERMS(blocks, plans[0], {"moveToTable(r2)"});
    CHECK_TERMS(blocks, plans[1], {"moveToTable(r2)", "moveToTable(r1)", "moveToTable(a1)"});
    CHECK(monitor.situation().holds("on(r1,o2) & on(o2,m2) & on(m2,e1) & ontable(e1)"));
}

TEST_CASE("many threads pushing at once lose nothing and keep each thread's order", "[queue][threads]") {
    const auto blocks = golem_test::blocks();
    auto queue = std::make_shared<golem::QueueExogenous>();
    const std::vector<std::string> movers{"r1", "o1", "m1"};
    const std::vector<std::string> targets{"e1", "a1", "i1", "s1", "n", "f"};
    std::vector<std::thread> pushers;
    for (const auto& mover : movers) {
        pushers.emplace_back([&, mover] {
            for (int round = 0; round < 5; ++round)
                for (const auto& target : targets) queue->push(blocks, "move(" + mover + "," + target + ")");
        });
    }
    for (auto& t : pushers) t.join();
    golem::Monitor probe(golem::Program::parse(blocks, "nil"));
    const std::string text = queue->next(blocks, probe.situation(), 1).to_string();
    CHECK(queue->pending() == 0);

    std::map<std::string, std::vector<std::string>> moved;  // mover -> targets, in the order drained
    for (auto at = text.find("move("); at != std::string::npos; at = text.find("move(", at + 1)) {
        const auto comma = text.find(',', at);
        const auto close = text.find(')', comma);
        moved[text.substr(at + 5, comma - at - 5)].push_back(text.substr(comma + 1, close - comma - 1));
    }
    for (const auto& mover : movers) {
        INFO("mover " << mover);
        std::vector<std::string> expected;
        for (int round = 0; round < 5; ++round) expected.insert(expected.end(), targets.begin(), targets.end());
        CHECK(moved[mover] == expected);
    }
}
