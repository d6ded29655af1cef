// Monitor::step() in the application's own loop does exactly what run()
// does; the executor sees every action the robot commits to.
#include <catch2/catch.hpp>

#include <memory>
#include <sstream>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

struct ActionLog : golem::ActionExecutor {
    std::vector<std::string> actions;
    std::size_t fail_at = 0;  // 1-based; 0: never
    golem::ExecutionResult execute(const golem::Term& action, const golem::Situation&, const golem::Situation&) override {
        actions.push_back(action.to_string());
        if (actions.size() == fail_at) return {false, "the gripper slipped"};
        return {};
    }
};

}  // namespace

TEST_CASE("stepping a monitor gives the same trace as running it", "[stepping]") {
    const auto blocks = golem_test::blocks();
    std::ostringstream ran;
    std::ostringstream stepped;
    {
        golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
        monitor.set_exogenous_source(golem_test::paper_exogenous(blocks));
        monitor.add_observer(std::make_shared<golem::JsonlTrace>(ran, "blocks"));
        CHECK(monitor.run().status == golem::Status::Completed);
    }
    {
        golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
        monitor.set_exogenous_source(golem_test::paper_exogenous(blocks));
        monitor.add_observer(std::make_shared<golem::JsonlTrace>(stepped, "blocks"));
        std::size_t calls = 0;
        golem::StepResult r;
        do {
            r = monitor.step();
            ++calls;
        } while (r.status == golem::Status::Running);
        CHECK(r.status == golem::Status::Completed);
        CHECK(calls == monitor.steps() + 1);  // the last call finds the program final
    }
    CHECK(ran.str() == stepped.str());
    CHECK_FALSE(ran.str().empty());
}

TEST_CASE("the executor performs every action the robot commits to", "[stepping][executor]") {
    const auto blocks = golem_test::blocks();
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
    monitor.set_exogenous_source(golem_test::paper_exogenous(blocks));
    auto log = std::make_shared<ActionLog>();
    monitor.set_executor(log);
    const golem::Outcome outcome = monitor.run();
    // every action of the final situation that is not exogenous
    CHECK(log->actions == std::vector<std::string>{"moveToTable(r2)", "move(m2,e1)", "moveToTable(r2)",
                                                   "moveToTable(r1)", "moveToTable(a1)", "move(o2,m2)",
                                                   "move(r1,o2)"});
    CHECK(outcome.status == golem::Status::Completed);
}

TEST_CASE("an executor that fails ends the run with status Failed", "[stepping][executor]") {
    const auto blocks = golem_test::blocks();
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
    auto log = std::make_shared<ActionLog>();
    log->fail_at = 2;
    monitor.set_executor(log);
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::Failed);
    CHECK(outcome.message.find("move(o1,m1)") != std::string::npos);
    CHECK(outcome.message.find("the gripper slipped") != std::string::npos);
    CHECK(log->actions.size() == 2);
}
