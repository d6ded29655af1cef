// Every search golem runs has a budget, and a run that reaches one ends
// with status budget_exhausted (exit 3), the budget named, in the
// situation the world is really in (issue 18; docs/design.md, "Exit
// statuses").
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

const std::string kToy = golem_test::source_path("tests/domains/toy.pl");

std::string work_file(const std::string& name, const std::string& text) {
    const std::string path = std::string(GOLEM_TEST_WORK_DIR) + "/" + name;
    std::ofstream(path) << text;
    return path;
}

nlohmann::json end_event(const std::string& jsonl) {
    std::istringstream lines(jsonl);
    std::string line;
    nlohmann::json end;
    while (std::getline(lines, line)) {
        if (line.empty() || line[0] != '{') continue;
        const auto event = nlohmann::json::parse(line);
        if (event["event"] == "end") end = event;
    }
    return end;
}

/// Runs `program` of the toy domain with `options`, `exogenous` happening
/// after the first step.
golem::Outcome toy_run(const std::string& program, const std::string& exogenous, const golem::MonitorOptions& options) {
    const auto toy = golem_test::toy();
    golem::Monitor monitor(golem::Program::parse(toy, program), options);
    auto queue = std::make_shared<golem::QueueExogenous>();
    queue->push(toy, exogenous);
    monitor.set_exogenous_source(queue);
    return monitor.run();
}

}  // namespace

TEST_CASE("an exogenous program that never ends stops at its budget, after the step it followed", "[budget]") {
    golem::MonitorOptions options;
    options.lookahead_inferences = 200000;
    const golem::Outcome outcome = toy_run("a : a", "while(true, ?(true))", options);
    CHECK(outcome.status == golem::Status::BudgetExhausted);
    CHECK_THAT(outcome.message, Catch::Contains("exogenous program") && Catch::Contains("200000 inferences"));
    CHECK(golem_test::texts(outcome.situation.actions()) == std::vector<std::string>{"a"});
}

TEST_CASE("a run stopped at a budget while it checks a disturbance ends where the disturbance led", "[budget]") {
    golem::MonitorOptions options;
    options.lookahead_inferences = 10000;
    options.recovery_nodes = 200;
    // after a : a the counter is 3 and raise_to(2) can never end: neither
    // lookahead can say so, and the complete one stops at its node budget
    const golem::Outcome outcome = toy_run("raise_to(2)", "a : a", options);
    CHECK(outcome.status == golem::Status::BudgetExhausted);
    CHECK_THAT(outcome.message, Catch::Contains("node budget of 200 configurations"));
    CHECK(golem_test::texts(outcome.situation.actions()) == std::vector<std::string>{"a", "a", "a"});
}

TEST_CASE("golem run exits 3 at any budget, and the JSONL end event says budget_exhausted", "[budget][cli]") {
    const std::string looping = work_file("budget-loop.exo", "while(true, ?(true))\n");
    const std::string twice = work_file("budget-twice.exo", "a : a\n");
    const std::string blocks = golem_test::source_path("domains/blocks/blocks.pl");
    const std::string paper = golem_test::source_path("domains/blocks/paper-5.2.exo");
    struct Case {
        const char* what;
        std::string arguments;
        const char* message;
    };
    const Case cases[] = {
        {"exogenous program", kToy + " --exo " + looping + " --lookahead-inferences 100000", "100000 inferences"},
        {"termination check", kToy + " --exo " + twice + " --lookahead-inferences 10000 --recovery-nodes 100",
         "node budget of 100 configurations"},
        {"recovery nodes", blocks + " --program 'tower : ?(goal)' --exo " + paper + " --recovery-nodes 5",
         "node budget of 5 situations"},
        {"recovery seconds", blocks + " --program 'tower : ?(goal)' --exo " + paper + " --recovery-seconds 1e-9",
         "time budget"},
    };
    for (const auto& c : cases) {
        INFO(c.what);
        const auto jsonl = golem_test::cli("run " + c.arguments + " --trace jsonl", false);
        CHECK(jsonl.status == 3);
        const auto end = end_event(jsonl.out);
        CHECK(end["status"] == "budget_exhausted");
        CHECK_THAT(end["message"].get<std::string>(), Catch::Contains(c.message));
        const auto text = golem_test::cli("run " + c.arguments, false);
        CHECK(text.status == 3);
        CHECK_THAT(text.out, Catch::Contains("Out of budget: ") && Catch::Contains(c.message));
    }
}
