// Typed action handlers (Monitor::on_action): decoded arguments, the
// check at the start of a run, actions that take time, time out or are
// cancelled, and failures handled as disturbances (the world did not do
// the action): a locked door is worked around, a transient failure is
// retried, a door with no way round ends unrecoverable with the reason.
// The office domain (examples/05_robot_loop/office.pl): the hall opens onto
// o3 and o4, o3 onto o4; deliver(o4) is go(o4) : give_mail(o4).
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

golem::Domain office() { return golem::Domain::load(golem_test::source_path("examples/05_robot_loop/office.pl")); }

/// Records what the handlers were called with.
struct Calls {
    std::vector<std::string> actions;
    std::vector<std::string> rooms;  // go's argument, decoded
};

/// A handler for give_mail/1 that always succeeds.
golem::ActionHandler succeeding(Calls& calls) {
    return [&calls](const golem::ActionCall& call, std::shared_ptr<golem::ActionRun> run) {
        calls.actions.push_back(call.action.to_string());
        run->succeed();
    };
}

}  // namespace

TEST_CASE("a handler per action gets its arguments decoded", "[actions]") {
    const auto domain = office();
    golem::Monitor monitor(*domain.default_program());
    Calls calls;
    monitor.on_action("go", 1, [&calls](const golem::ActionCall& call, std::shared_ptr<golem::ActionRun> run) {
        calls.actions.push_back(call.action.to_string());
        REQUIRE(call.name == "go");
        REQUIRE(call.args.size() == 1);
        calls.rooms.push_back(call.args[0].name());
        CHECK(call.step == 1);
        CHECK(call.before.actions().empty());
        CHECK(call.after.actions().size() == 1);
        run->succeed();
    });
    monitor.on_action("give_mail", 1, succeeding(calls));
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::Completed);
    CHECK(calls.actions == std::vector<std::string>{"go(o4)", "give_mail(o4)"});
    CHECK(calls.rooms == std::vector<std::string>{"o4"});
}

TEST_CASE("a run with handlers starts only when every action has one", "[actions]") {
    const auto domain = office();
    Calls calls;
    {
        golem::Monitor monitor(*domain.default_program());
        monitor.on_action("go", 1, succeeding(calls));
        CHECK_THROWS_WITH(monitor.step(), Catch::Contains("no handler for the primitive actions give_mail/1"));
    }
    {
        golem::Monitor monitor(*domain.default_program());
        monitor.on_action("go", 1, succeeding(calls));
        monitor.on_action("give_mail", 1, succeeding(calls));
        monitor.on_action("fly", 2, succeeding(calls));
        CHECK_THROWS_WITH(monitor.step(), Catch::Contains("does not declare as primitive actions: fly/2"));
    }
    {
        golem::Monitor monitor(*domain.default_program());
        monitor.on_action("go", 1, succeeding(calls));
        monitor.on_any_action(succeeding(calls));  // the fallback covers give_mail/1
        CHECK(monitor.run().status == golem::Status::Completed);
    }
    {
        golem::Monitor monitor(*domain.default_program());
        monitor.on_any_action(succeeding(calls));
        monitor.set_executor(std::make_shared<golem::SimulatedExecutor>());
        CHECK_THROWS_WITH(monitor.step(), Catch::Contains("both an executor and action handlers"));
    }
    CHECK(calls.actions == std::vector<std::string>{"go(o4)", "give_mail(o4)"});
}

TEST_CASE("a failed action is a disturbance: a locked door is worked around", "[actions][failures]") {
    const auto domain = office();
    for (const auto mode : {golem::Mode::Cautious, golem::Mode::Brave}) {
        INFO("mode " << golem::to_string(mode));
        golem::MonitorOptions options;
        options.mode = mode;
        golem::Monitor monitor(*domain.default_program(), options);
        std::ostringstream trace;
        monitor.add_observer(std::make_shared<golem::JsonlTrace>(trace, "office"));
        monitor.on_any_action([&domain](const golem::ActionCall& call, std::shared_ptr<golem::ActionRun> run) {
            // the door from the hall to o4 is locked: the sensor saw it
            if (call.action.to_string() == "go(o4)" && call.before.actions().empty())
                run->fail("the door is locked", golem::Program::parse_exogenous(domain, "lock(hall, o4)"));
            else
                run->succeed();
        });
        golem::StepResult first = monitor.step();
        REQUIRE(first.failure);
        CHECK(first.failure->action.to_string() == "go(o4)");
        CHECK(first.failure->message == "the door is locked");
        REQUIRE(first.exogenous);
        CHECK(first.exogenous->outcome == golem::ExogenousOutcome::Recovered);
        // the world is where it was, plus the lock: not at o4
        CHECK_TERMS(domain, golem_test::texts(monitor.situation().actions()), {"lock(hall,o4)"});
        CHECK_TERMS(domain, golem_test::texts(first.exogenous->plan), {"go(o3)", "go(o4)"});
        const golem::Outcome outcome = monitor.run();
        CHECK(outcome.status == golem::Status::Completed);
        CHECK_TERMS(domain, golem_test::texts(outcome.situation.actions()),
                    {"lock(hall,o4)", "go(o3)", "go(o4)", "give_mail(o4)"});
        CHECK_THAT(trace.str(), Catch::Contains("{\"event\":\"action_failed\",\"n\":1,\"action\":\"go(o4)\","
                                                "\"message\":\"the door is locked\"}"));
    }
}

TEST_CASE("a transient failure is repaired by retrying the action", "[actions][failures]") {
    const auto domain = office();
    golem::Monitor monitor(*domain.default_program());
    int attempts = 0;
    monitor.on_any_action([&attempts](const golem::ActionCall& call, std::shared_ptr<golem::ActionRun> run) {
        if (call.name == "go" && ++attempts == 1)
            run->fail("the wheels slipped");  // nothing else changed
        else
            run->succeed();
    });
    const golem::StepResult first = monitor.step();
    REQUIRE(first.exogenous);
    CHECK(first.exogenous->outcome == golem::ExogenousOutcome::Recovered);
    CHECK_TERMS(domain, golem_test::texts(first.exogenous->plan), {"go(o4)"});
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::Completed);
    CHECK(attempts == 2);
    CHECK_TERMS(domain, golem_test::texts(outcome.situation.actions()), {"go(o4)", "give_mail(o4)"});
}

TEST_CASE("a failure no plan repairs ends unrecoverable, with the reason", "[actions][failures]") {
    const auto domain = office();
    golem::Monitor monitor(*domain.default_program());
    monitor.on_any_action([&domain](const golem::ActionCall& call, std::shared_ptr<golem::ActionRun> run) {
        if (call.name == "go")
            run->fail("both doors to o4 are locked",
                      golem::Program::parse_exogenous(domain, "lock(hall, o4) : lock(o3, o4)"));
        else
            run->succeed();
    });
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::Unrecoverable);
    CHECK_THAT(outcome.message, Catch::StartsWith("the world did not do go(o4) (both doors to o4 are locked); "));
    CHECK_THAT(outcome.message, Catch::Contains("no recovery plan of at most 3 actions repairs it"));
    CHECK_TERMS(domain, golem_test::texts(outcome.situation.actions()), {"lock(hall,o4)", "lock(o3,o4)"});
}

TEST_CASE("a handler can still end the run, and one that throws ends it too", "[actions][failures]") {
    const auto domain = office();
    {
        golem::Monitor monitor(*domain.default_program());
        monitor.on_any_action([](const golem::ActionCall&, std::shared_ptr<golem::ActionRun> run) {
            run->abort("the robot's arm is broken");
        });
        const golem::Outcome outcome = monitor.run();
        CHECK(outcome.status == golem::Status::Failed);
        CHECK_THAT(outcome.message, Catch::Contains("the robot's arm is broken"));
    }
    {
        golem::Monitor monitor(*domain.default_program());
        monitor.on_any_action([](const golem::ActionCall&, std::shared_ptr<golem::ActionRun>) {
            throw std::runtime_error("driver crashed");
        });
        const golem::Outcome outcome = monitor.run();
        CHECK(outcome.status == golem::Status::Failed);
        CHECK_THAT(outcome.message, Catch::Contains("its handler threw: driver crashed"));
    }
}

TEST_CASE("an action that takes time reports from another thread", "[actions][threads]") {
    const auto domain = office();
    golem::Monitor monitor(*domain.default_program());
    std::vector<std::thread> workers;
    monitor.on_any_action([&workers](const golem::ActionCall&, std::shared_ptr<golem::ActionRun> run) {
        CHECK(run->status() == golem::ActionStatus::Running);
        workers.emplace_back([run] {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            run->succeed();
        });
    });
    const golem::Outcome outcome = monitor.run();
    for (auto& w : workers) w.join();
    CHECK(outcome.status == golem::Status::Completed);
    CHECK(workers.size() == 2);
}

TEST_CASE("an action past its timeout is cancelled and counts as failed", "[actions][failures][threads]") {
    const auto domain = office();
    golem::Monitor monitor(*domain.default_program());
    std::atomic<int> cancelled{0};
    int calls = 0;
    monitor.on_action(
        "go", 1,
        [&](const golem::ActionCall&, std::shared_ptr<golem::ActionRun> run) {
            if (++calls == 1) {
                run->on_cancel([&cancelled] { ++cancelled; });  // never reports: it hangs
            } else {
                run->succeed();
            }
        },
        golem::ActionOptions{0.05});
    monitor.on_any_action([](const golem::ActionCall&, std::shared_ptr<golem::ActionRun> run) { run->succeed(); });
    const golem::StepResult first = monitor.step();
    REQUIRE(first.failure);
    CHECK_THAT(first.failure->message, Catch::Contains("did not finish within its timeout of 0.05 s"));
    CHECK(cancelled == 1);
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::Completed);  // retried
    CHECK(calls == 2);
}

TEST_CASE("request_stop cancels the action in progress", "[actions][threads]") {
    const auto domain = office();
    golem::Monitor monitor(*domain.default_program());
    std::atomic<bool> started{false};
    std::atomic<bool> cancelled{false};
    monitor.on_any_action([&](const golem::ActionCall&, std::shared_ptr<golem::ActionRun> run) {
        run->on_cancel([&cancelled] { cancelled = true; });
        started = true;  // and never reports
    });
    std::thread stopper([&] {
        while (!started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        monitor.request_stop("the operator pressed stop");
    });
    const golem::Outcome outcome = monitor.run();
    stopper.join();
    CHECK(outcome.status == golem::Status::Stopped);
    CHECK(outcome.message == "the operator pressed stop");
    CHECK(cancelled);
    CHECK(outcome.situation.actions().empty());  // the action did not complete
}

TEST_CASE("a sensor's handshake: the monitor waits for the report of each step", "[actions][threads][exogenous]") {
    const auto domain = office();
    golem::Monitor monitor(*domain.default_program());
    auto queue = std::make_shared<golem::QueueExogenous>(golem::QueueExogenous::Handshake{10});
    monitor.set_exogenous_source(queue);
    // The sensor answers each request; during step 1 the hall door to o4
    // locks behind the robot (harmless: it is in o4).
    std::thread sensor([&] {
        while (const auto step = queue->wait_for_request(10)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));  // a slow sensor: no race
            if (*step == 1) queue->push(domain, "lock(hall, o4)");
            queue->step_reported(*step);
        }
    });
    const golem::StepResult first = monitor.step();
    const golem::Outcome outcome = monitor.run();
    queue->close();
    sensor.join();
    REQUIRE(first.exogenous);
    CHECK(first.exogenous->program.to_string() == "lock(hall,o4)");
    CHECK(first.exogenous->outcome == golem::ExogenousOutcome::Irrelevant);
    CHECK(outcome.status == golem::Status::Completed);
}

TEST_CASE("request_stop wakes a monitor waiting for a sensor's report", "[actions][threads][exogenous]") {
    const auto domain = office();
    golem::Monitor monitor(*domain.default_program());
    auto queue = std::make_shared<golem::QueueExogenous>(golem::QueueExogenous::Handshake{1e6});
    monitor.set_exogenous_source(queue);
    std::thread stopper([&] {
        queue->wait_for_request(1e6);  // the monitor waits for step 1's report, which never comes
        monitor.request_stop("shutting down");
    });
    const golem::Outcome outcome = monitor.run();
    stopper.join();
    CHECK(outcome.status == golem::Status::Stopped);
    CHECK(outcome.steps == 1);
}

TEST_CASE("golem replay repeats a run whose actions failed", "[actions][failures][cli]") {
    const auto domain = office();
    const std::string file = std::string(GOLEM_TEST_WORK_DIR) + "/office-failures.jsonl";
    {
        std::ofstream out(file);
        golem::Monitor monitor(*domain.default_program());
        monitor.add_observer(std::make_shared<golem::JsonlTrace>(out, golem_test::source_path("examples/05_robot_loop/office.pl")));
        monitor.on_any_action([&domain](const golem::ActionCall& call, std::shared_ptr<golem::ActionRun> run) {
            if (call.step == 1)
                run->fail("the door is locked", golem::Program::parse_exogenous(domain, "lock(hall, o4)"));
            else if (call.step == 2)
                run->fail("a person in the way");
            else
                run->succeed();
        });
        CHECK(monitor.run().status == golem::Status::Completed);
    }
    const auto replayed = golem_test::cli("replay " + file, true);
    CHECK(replayed.status == 0);
    CHECK_THAT(replayed.out, Catch::Contains("all the same"));
}
