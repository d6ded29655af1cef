// A robot that runs for hours: a run of 50,000 steps (20,000 in the
// sanitizer builds: tests/CMakeLists.txt) prints its whole trace in each
// format, abbreviating the situation of each step and printing the final
// one in full (issue 18).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

constexpr std::size_t kSteps = GOLEM_TEST_LONG_RUN_STEPS;

/// The toy domain's counter raised kSteps times by a loop (brave: the
/// cautious lookahead of a loop that long is quadratic by the paper's
/// definition, and not what this tests).
golem::Outcome long_run(std::shared_ptr<golem::Observer> trace) {
    const golem::Domain toy = golem_test::toy();
    golem::MonitorOptions options;
    options.mode = golem::Mode::Brave;
    golem::Monitor monitor(golem::Program::parse(toy, "while(neg(count(" + std::to_string(kSteps) + ")), a)"),
                           options);
    monitor.add_observer(std::move(trace));
    return monitor.run();
}

std::size_t occurrences(const std::string& text, const std::string& part) {
    std::size_t count = 0;
    for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++count;
    return count;
}

}  // namespace

TEST_CASE("a long run (50,000 steps, or 20,000 under sanitizers) prints its text trace, the final situation in full",
          "[long]") {
    std::ostringstream out;
    const golem::Outcome outcome = long_run(std::make_shared<golem::TextTrace>(out, false));
    REQUIRE(outcome.status == golem::Status::Completed);
    REQUIRE(outcome.situation.length() == kSteps);
    const std::string text = out.str();
    const auto final_line = text.rfind("Final situation: ");
    REQUIRE(final_line != std::string::npos);
    const std::string final_situation = text.substr(final_line);
    CHECK(occurrences(final_situation, "do(") == outcome.situation.length());
    CHECK(final_situation.find("s0") != std::string::npos);
    CHECK(final_situation.find("earlier actions") == std::string::npos);
    // the last step's situation: its 100 newest actions, then how many came before
    const auto last_step = text.rfind("Current situation: ", final_line);
    const std::string last_situation = text.substr(last_step, final_line - last_step);
    CHECK(occurrences(last_situation, "do(") == golem::kTraceSituationLimit);
    CHECK(last_situation.find("[" + std::to_string(outcome.situation.length() - golem::kTraceSituationLimit) +
                              " earlier actions]") != std::string::npos);
}

TEST_CASE("a long run (50,000 steps, or 20,000 under sanitizers) prints its JSONL trace, every line an event",
          "[long]") {
    std::ostringstream out;
    const golem::Outcome outcome = long_run(std::make_shared<golem::JsonlTrace>(out, "toy"));
    REQUIRE(outcome.status == golem::Status::Completed);
    std::istringstream lines(out.str());
    std::string line;
    std::size_t steps = 0;
    nlohmann::json last_step;
    nlohmann::json end;
    while (std::getline(lines, line)) {
        const auto event = nlohmann::json::parse(line);
        if (event["event"] == "step") {
            ++steps;
            last_step = event;
        }
        if (event["event"] == "end") end = event;
    }
    CHECK(steps == outcome.steps);
    CHECK(last_step["situation"].size() == golem::kTraceSituationLimit);
    CHECK(last_step["situation_earlier"] == outcome.situation.length() - golem::kTraceSituationLimit);
    REQUIRE(end.is_object());
    CHECK(end["situation"].size() == outcome.situation.length());
    CHECK(end["situation"].size() == kSteps);
}
