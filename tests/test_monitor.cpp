// The monitor of Section 4.2: a disturbance that does not matter causes
// no recovery; one that blocks every completion is repaired by the
// first shortest plan; one that no plan within the bound repairs ends
// the run as unrecoverable; one that cannot happen is ignored.
#include <catch2/catch.hpp>

#include <memory>

#include "golem/exogenous.hpp"
#include "golem/monitor.hpp"
#include "support/prolog_test.hpp"

namespace {

std::vector<std::string> texts(const std::vector<golem::Term>& terms) {
    std::vector<std::string> out;
    for (const auto& t : terms) out.push_back(t.to_string());
    return out;
}

/// Runs tower : ?(goal) with one exogenous program after the first step
/// (the test that picks e1 as the base of "rome").
golem::StepResult first_step_with(const std::string& exogenous, std::size_t max_recovery = 3) {
    const auto blocks = golem_test::blocks();
    golem::MonitorOptions options;
    options.max_recovery = max_recovery;
    auto monitor = std::make_unique<golem::Monitor>(golem::Program::parse(blocks, "tower : ?(goal)"), options);
    monitor->set_exogenous_source(std::make_shared<golem::ScriptedExogenous>(
        std::vector<golem::Program>{golem::Program::parse_exogenous(blocks, exogenous)}));
    return monitor->step();
}

}  // namespace

TEST_CASE("an exogenous program that does not matter causes no recovery", "[monitor]") {
    const auto blocks = golem_test::blocks();
    const golem::StepResult r = first_step_with("move(n,m1)");
    REQUIRE(r.status == golem::Status::Running);
    REQUIRE(r.exogenous);
    CHECK(r.exogenous->outcome == golem::ExogenousOutcome::Irrelevant);
    CHECK_FALSE(r.exogenous->relevant());
    CHECK(r.exogenous->plan.empty());
    CHECK(r.exogenous->next_program == r.step->program);
    CHECK_TERMS(blocks, golem_test::texts(r.exogenous->next_situation.actions()), {"move(n,m1)"});
}

TEST_CASE("an exogenous program that blocks every completion is repaired by the shortest plan", "[monitor]") {
    const auto blocks = golem_test::blocks();
    // f on e1: rome's base is covered; only f itself can be moved off
    const golem::StepResult r = first_step_with("move(f,e1)");
    REQUIRE(r.status == golem::Status::Running);
    CHECK(r.exogenous->outcome == golem::ExogenousOutcome::Recovered);
    CHECK(r.exogenous->relevant());
    CHECK_TERMS(blocks, texts(r.exogenous->plan), {"moveToTable(f)"});
    CHECK_TERM(blocks, r.exogenous->next_program.to_string(), "moveToTable(f) : " + r.step->program.to_string());
}

TEST_CASE("recovery plans are the first shortest in declaration order", "[monitor]") {
    const auto blocks = golem_test::blocks();
    // n on e1 and f on n: two actions are needed, f first
    const golem::StepResult r = first_step_with("move(n,e1) : move(f,n)");
    REQUIRE(r.exogenous->outcome == golem::ExogenousOutcome::Recovered);
    CHECK_TERMS(blocks, texts(r.exogenous->plan), {"moveToTable(f)", "moveToTable(n)"});
}

TEST_CASE("a disturbance that no plan within the bound repairs is unrecoverable", "[monitor]") {
    const auto blocks = golem_test::blocks();
    const golem::StepResult r = first_step_with("move(n,e1) : move(f,n)", 1);
    CHECK(r.status == golem::Status::Unrecoverable);
    CHECK(r.exogenous->outcome == golem::ExogenousOutcome::Unrecoverable);
    CHECK(r.exogenous->relevant());
    CHECK(r.message.find("at most 1 action") != std::string::npos);
    CHECK_TERMS(blocks, golem_test::texts(r.exogenous->next_situation.actions()), {"move(n,e1)", "move(f,n)"});
}

TEST_CASE("an exogenous program that cannot happen is ignored and leaves the model as it was", "[monitor]") {
    const auto blocks = golem_test::blocks();
    const golem::StepResult r = first_step_with("move(e1,e1)");
    REQUIRE(r.status == golem::Status::Running);
    CHECK(r.exogenous->outcome == golem::ExogenousOutcome::Impossible);
    CHECK(r.exogenous->actions.empty());
    CHECK(r.exogenous->next_situation == r.step->situation);
    CHECK(r.exogenous->next_program == r.step->program);
}

TEST_CASE("nothing happening (noOp) is no discrepancy", "[monitor]") {
    const golem::StepResult r = first_step_with("noOp");
    CHECK(r.exogenous->outcome == golem::ExogenousOutcome::None);
    CHECK(r.exogenous->next_situation == r.step->situation);
}

TEST_CASE("a monitor that has ended does nothing more", "[monitor]") {
    const auto blocks = golem_test::blocks();
    golem::Monitor monitor(golem::Program::parse(blocks, "?(goal)"));
    const golem::StepResult first = monitor.step();
    CHECK(first.status == golem::Status::Stuck);
    CHECK_FALSE(first.step);
    const golem::StepResult again = monitor.step();
    CHECK(again.status == golem::Status::Stuck);
    CHECK(monitor.steps() == 0);
}
