// The execution trace of the paper's Section 5.2, as a regression test.
//
// The expected program states, situations and recoveries are the ones
// the paper prints, typos corrected (unbalanced parentheses in its
// "New program" lines); they are compared as Prolog terms, both through
// the C++ API and through the CLI's JSONL trace.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <sstream>

#include "golem/exogenous.hpp"
#include "golem/monitor.hpp"
#include "support/prolog_test.hpp"

namespace {

const char* const kExoFile = "domains/blocks/paper-5.2.exo";

/// What the paper prints after a step: the program state, and the
/// situation when it prints one.
struct PaperStep {
    const char* program;
    const char* situation;  // nullptr: the paper does not print it
};

const std::map<std::size_t, PaperStep>& paper_steps() {
    static const std::map<std::size_t, PaperStep> steps{
        {1,
         {"(nil : pi(b1,?(m(b1)) : move(b1,e1) : pi(b2,?(o(b2)) : move(b2,b1) : pi(b3,?(r(b3)) : move(b3,b2))))) "
          ": ?(goal)",
          "s0"}},
        {2,
         {"(nil : move(m2,e1) : pi(b2,?(o(b2)) : move(b2,m2) : pi(b3,?(r(b3)) : move(b3,b2)))) : ?(goal)",
          "do(move(i2,o3), do(move(f,n), do(move(n,m1), s0)))"}},
        // program (2) of the paper, reached after two quiet steps
        {5, {"(nil : move(o2,m2) : pi(b3,?(r(b3)) : move(b3,o2))) : ?(goal)", nullptr}},
        {6,
         {"(nil : moveToTable(r1) : moveToTable(a1)) : (nil : move(o2,m2) : pi(b3,?(r(b3)) : move(b3,o2))) : "
          "?(goal)",
          "do(moveToTable(r2), do(move(r2,r1), do(move(r1,a1), do(move(a1,o2), do(move(m2,e1), "
          "do(moveToTable(r2), do(move(r2,o2), do(move(i1,o1), do(move(i2,o3), do(move(f,n), "
          "do(move(n,m1), s0)))))))))))"}},
    };
    return steps;
}

/// The recoveries: after which step, the plan, and the new program.
struct PaperRecovery {
    std::vector<std::string> plan;
    const char* program;
};

const std::map<std::size_t, PaperRecovery>& paper_recoveries() {
    static const std::map<std::size_t, PaperRecovery> recoveries{
        {2,
         {{"moveToTable(r2)"},
          "moveToTable(r2) : (nil : move(m2,e1) : pi(b2,?(o(b2)) : move(b2,m2) : pi(b3,?(r(b3)) : "
          "move(b3,b2)))) : ?(goal)"}},
        {5,
         {{"moveToTable(r2)", "moveToTable(r1)", "moveToTable(a1)"},
          "(moveToTable(r2) : moveToTable(r1) : moveToTable(a1)) : (nil : move(o2,m2) : pi(b3,?(r(b3)) : "
          "move(b3,o2))) : ?(goal)"}},
    };
    return recoveries;
}

/// The whole run: the paper's disturbances and corrections, then the
/// rest of the program building "rome" as e1, m2, o2, r1.
const std::vector<std::string> kFinalSituation{
    "move(n,m1)",      "move(f,n)",       "move(i2,o3)",     "move(i1,o1)", "move(r2,o2)",
    "moveToTable(r2)", "move(m2,e1)",     "move(a1,o2)",     "move(r1,a1)", "move(r2,r1)",
    "moveToTable(r2)", "moveToTable(r1)", "moveToTable(a1)", "move(o2,m2)", "move(r1,o2)"};

std::string do_term(const std::vector<std::string>& actions) {
    std::string s = "s0";
    for (const auto& a : actions) s = "do(" + a + "," + s + ")";
    return s;
}

/// Records the run through the Observer interface.
struct Recorder : golem::Observer {
    std::map<std::size_t, std::pair<std::string, std::string>> steps;  // program, situation
    std::map<std::size_t, std::pair<std::vector<std::string>, std::string>> recoveries;
    std::vector<golem::ExogenousOutcome> outcomes;
    void on_step(const golem::Step& s) override {
        steps[s.number] = {s.program.to_string(), s.situation.to_string()};
    }
    void on_exogenous(const golem::Step&, const golem::ExogenousReport& r) override {
        outcomes.push_back(r.outcome);
    }
    void on_recovery(const golem::Step& s, const golem::ExogenousReport& r) override {
        std::vector<std::string> plan;
        for (const auto& a : r.plan) plan.push_back(a.to_string());
        recoveries[s.number] = {plan, r.next_program.to_string()};
    }
};

}  // namespace

TEST_CASE("Section 5.2 trace through the C++ API", "[paper]") {
    const auto blocks = golem_test::blocks();
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
    monitor.set_exogenous_source(std::make_shared<golem::ScriptedExogenous>(
        golem::ScriptedExogenous::from_file(blocks, golem_test::source_path(kExoFile))));
    auto recorder = std::make_shared<Recorder>();
    monitor.add_observer(recorder);
    const golem::Outcome outcome = monitor.run();

    for (const auto& [n, expected] : paper_steps()) {
        INFO("step " << n);
        REQUIRE(recorder->steps.count(n) == 1);
        CHECK_TERM(blocks, recorder->steps[n].first, expected.program);
        if (expected.situation != nullptr) CHECK_TERM(blocks, recorder->steps[n].second, expected.situation);
    }
    CHECK(recorder->recoveries.size() == paper_recoveries().size());
    for (const auto& [n, expected] : paper_recoveries()) {
        INFO("recovery after step " << n);
        REQUIRE(recorder->recoveries.count(n) == 1);
        CHECK_TERMS(blocks, recorder->recoveries[n].first, expected.plan);
        CHECK_TERM(blocks, recorder->recoveries[n].second, expected.program);
    }
    // the first disturbance does not matter ("No recovery necessary")
    REQUIRE(recorder->outcomes.size() >= 5);
    CHECK(recorder->outcomes[0] == golem::ExogenousOutcome::Irrelevant);
    CHECK(recorder->outcomes[2] == golem::ExogenousOutcome::None);
    CHECK(recorder->outcomes[3] == golem::ExogenousOutcome::None);

    CHECK(outcome.status == golem::Status::Completed);
    CHECK_TERMS(blocks, golem_test::texts(outcome.situation.actions()), kFinalSituation);
    CHECK(outcome.situation.holds("spellsRome"));
    CHECK(outcome.situation.holds("ontable(e1) & on(m2,e1) & on(o2,m2) & on(r1,o2) & clear(r1)"));
}

// A library predicate golem calls is autoloaded at its first call,
// compiled from source, unless a module imports it: then it is in the
// saved state the runtime starts from.  One such call cost a run several
// milliseconds of reading library(terms).
TEST_CASE("the Section 5.2 trace loads no Prolog file after its domain", "[paper][start-up]") {
    const auto blocks = golem_test::blocks();
    const auto loaded = [&] { return golem_test::solutions(blocks, "F", "source_file(F)"); };
    const std::vector<std::string> before = loaded();
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
    monitor.set_exogenous_source(std::make_shared<golem::ScriptedExogenous>(
        golem::ScriptedExogenous::from_file(blocks, golem_test::source_path(kExoFile))));
    REQUIRE(monitor.run().status == golem::Status::Completed);
    CHECK(loaded() == before);
}

TEST_CASE("Section 5.2 trace through the CLI's JSONL output", "[paper][cli]") {
    const auto blocks = golem_test::blocks();
    const auto result = golem_test::run_command(std::string(GOLEM_CLI) + " run " +
                                                golem_test::source_path("domains/blocks/blocks.pl") + " --exo " +
                                                golem_test::source_path(kExoFile) + " --trace jsonl");
    REQUIRE(result.status == 0);

    std::map<std::size_t, nlohmann::json> steps;
    std::map<std::size_t, nlohmann::json> recoveries;
    std::vector<nlohmann::json> exogenous;
    nlohmann::json start;
    nlohmann::json end;
    std::istringstream lines(result.out);
    std::string line;
    while (std::getline(lines, line)) {
        const auto event = nlohmann::json::parse(line);
        const std::string kind = event.at("event");
        if (kind == "start") start = event;
        if (kind == "step") steps[event.at("n").get<std::size_t>()] = event;
        if (kind == "recovery") recoveries[event.at("n").get<std::size_t>()] = event;
        if (kind == "exogenous") exogenous.push_back(event);
        if (kind == "end") end = event;
    }
    CHECK(start.at("mode") == "cautious");
    CHECK_TERM(blocks, start.at("program").get<std::string>(), "tower : ?(goal)");

    for (const auto& [n, expected] : paper_steps()) {
        INFO("step " << n);
        REQUIRE(steps.count(n) == 1);
        CHECK_TERM(blocks, steps[n].at("program").get<std::string>(), expected.program);
        if (expected.situation != nullptr)
            CHECK_TERM(blocks, do_term(steps[n].at("situation").get<std::vector<std::string>>()),
                       expected.situation);
    }
    CHECK(steps.at(3).at("kind") == "action");
    CHECK_TERM(blocks, steps.at(3).at("action").get<std::string>(), "moveToTable(r2)");
    CHECK(steps.at(1).at("kind") == "test");

    CHECK(recoveries.size() == paper_recoveries().size());
    for (const auto& [n, expected] : paper_recoveries()) {
        INFO("recovery after step " << n);
        REQUIRE(recoveries.count(n) == 1);
        CHECK_TERMS(blocks, recoveries[n].at("plan").get<std::vector<std::string>>(), expected.plan);
        CHECK_TERM(blocks, recoveries[n].at("program").get<std::string>(), expected.program);
    }
    REQUIRE(exogenous.size() >= 5);
    CHECK(exogenous[0].at("relevant") == false);
    CHECK_TERMS(blocks, exogenous[0].at("actions").get<std::vector<std::string>>(),
                {"move(n,m1)", "move(f,n)", "move(i2,o3)"});
    CHECK(exogenous[1].at("relevant") == true);
    CHECK(exogenous[2].at("program") == "noOp");

    CHECK(end.at("status") == "completed");
    CHECK(end.at("steps") == steps.size());
    CHECK_TERMS(blocks, end.at("situation").get<std::vector<std::string>>(), kFinalSituation);
}

TEST_CASE("Section 5.2 trace in plain swipl at the paper's prompt", "[paper][swipl]") {
    const auto blocks = golem_test::blocks();
    const std::string command = "cd " + golem_test::source_path("") + " && grep -v '^%' " + kExoFile + " | " +
                                GOLEM_SWIPL +
                                " -q -g \"onlineEM((tower : ?(goal)), s0, S), print(final(S)), nl\" -t halt "
                                "prolog/golem.pl domains/blocks/blocks.pl";
    const auto result = golem_test::run_command(command);
    REQUIRE(result.status == 0);
    std::vector<std::string> new_programs;
    std::string final_situation;
    std::istringstream lines(result.out);
    std::string line;
    const std::string marker = "New program = ";
    while (std::getline(lines, line)) {
        if (line.rfind(marker, 0) == 0) new_programs.push_back(line.substr(marker.size()));
        if (line.rfind("final(", 0) == 0) final_situation = line;
    }
    CHECK_TERMS(blocks, new_programs, {paper_recoveries().at(2).program, paper_recoveries().at(5).program});
    CHECK_TERM(blocks, final_situation, "final(" + do_term(kFinalSituation) + ")");
    CHECK(result.out.find("No recovery necessary. Proceeding with the next step of program.") != std::string::npos);
}
