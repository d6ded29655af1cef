// Several monitors on several threads at once, and request_stop() from
// another thread.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

TEST_CASE("several monitors run at the same time on different threads", "[threads]") {
    const auto blocks = golem_test::blocks();
    const auto toy = golem_test::toy();
    const std::string exo = golem_test::source_path("domains/blocks/paper-5.2.exo");
    auto paper_run = [&] {
        std::ostringstream trace;
        golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
        monitor.set_exogenous_source(
            std::make_shared<golem::ScriptedExogenous>(golem::ScriptedExogenous::from_file(blocks, exo)));
        monitor.add_observer(std::make_shared<golem::JsonlTrace>(trace, "blocks"));
        monitor.run();
        return trace.str();
    };
    const std::string expected = paper_run();
    constexpr int kThreads = 4;
    std::vector<std::string> traces(kThreads);
    std::vector<golem::Status> toy_status(kThreads, golem::Status::Running);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
        threads.emplace_back([&, t] {
            traces[t] = paper_run();
            golem::Monitor counter(golem::Program::parse(toy, "raise_to(" + std::to_string(5 + t) + ")"));
            toy_status[t] = counter.run().status;
        });
    }
    for (auto& t : threads) t.join();
    for (int t = 0; t < kThreads; ++t) {
        INFO("thread " << t);
        CHECK(traces[t] == expected);
        CHECK(toy_status[t] == golem::Status::Completed);
    }
}

TEST_CASE("request_stop from another thread stops the run between steps", "[threads][stop]") {
    const auto toy = golem_test::toy();
    golem::MonitorOptions options;
    options.mode = golem::Mode::Brave;  // brave: a loop that never ends still steps
    golem::Monitor monitor(golem::Program::parse(toy, "while(true, a)"), options);
    std::atomic<bool> running{false};
    struct Started : golem::Observer {
        std::atomic<bool>& flag;
        explicit Started(std::atomic<bool>& f) : flag(f) {}
        void on_step(const golem::Step&) override { flag.store(true); }
    };
    monitor.add_observer(std::make_shared<Started>(running));
    std::optional<golem::Outcome> outcome;
    std::thread runner([&] { outcome = monitor.run(); });
    while (!running.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    monitor.request_stop();
    runner.join();
    REQUIRE(outcome);
    CHECK(outcome->status == golem::Status::Stopped);
    CHECK(outcome->steps > 0);
    CHECK(monitor.step().status == golem::Status::Stopped);
}
