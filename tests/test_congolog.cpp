// ConGolog programs under the execution monitor: the two shipped domains'
// traces (the coffee robot's prioritized interrupts with search blocks,
// and the kitchen's two concurrent dishes sharing one pan), pinned
// through the C++ API, the CLI's text and JSONL traces and replay; and
// the fast paths against the reference ones on seeded adversary runs of
// both.  The Trans and Final clauses themselves are tested in plain swipl
// (tests/prolog/test_congolog.pl).
//
// The expected runs were worked out by hand from the axioms and the exo
// scripts before the code ran them (see the domains' READMEs).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

golem::Domain coffee_robot() {
    return golem::Domain::load(golem_test::source_path("domains/coffee_robot/coffee_robot.pl"));
}
golem::Domain kitchen() { return golem::Domain::load(golem_test::source_path("domains/kitchen/kitchen.pl")); }

const char* const kCoffeeExo = "domains/coffee_robot/coffee_robot.exo";
const char* const kKitchenExo = "domains/kitchen/kitchen.exo";

// The coffee robot, 16 steps: it waits; serves o2 (a test binds the
// office, then kitchen, coffee); the battery drops, which the highest
// interrupt answers (dock, charge) while o3 asks too; o2's door closes,
// which breaks the delivery in progress: the monitor prefixes
// open_door(o2) to that search block only; the delivery resumes; then o3
// is served, and the robot waits.
const std::vector<std::string> kCoffeeActions{
    "wait",           "request_coffee(o2)", "go(kitchen)",        "pickup_coffee",  "battery_drop",
    "go(dock)",       "request_coffee(o3)", "charge",             "close_door(o2)", "open_door(o2)",
    "go(o2)",         "give_coffee(o2)",    "go(kitchen)",        "pickup_coffee",  "go(o3)",
    "give_coffee(o3)", "wait",              "wait"};

// The kitchen: the pan is spilled on while the pasta holds it (put it
// back, wash it, take it again), and again once the pasta is done (wash
// it); then the soup, and the final test.
const std::vector<std::string> kKitchenActions{
    "take_pan(pasta)", "spill",          "put_back_pan(pasta)", "wash_pan",      "take_pan(pasta)",
    "cook(pasta)",     "put_back_pan(pasta)", "spill",           "wash_pan",      "take_pan(soup)",
    "cook(soup)",      "put_back_pan(soup)"};

// Each scripted run is checked in both modes and under both evaluators.
const std::vector<std::pair<golem::Mode, golem::Evaluator>> kModesAndEvaluators{
    {golem::Mode::Cautious, golem::Evaluator::Native},
    {golem::Mode::Cautious, golem::Evaluator::Regression},
    {golem::Mode::Brave, golem::Evaluator::Native},
    {golem::Mode::Brave, golem::Evaluator::Regression}};

golem::MonitorOptions options_for(golem::Mode mode, golem::Evaluator evaluator) {
    golem::MonitorOptions options;
    options.mode = mode;
    options.evaluator = evaluator;
    return options;
}

struct Recorder : golem::Observer {
    std::vector<golem::ExogenousOutcome> outcomes;
    std::map<std::size_t, std::pair<std::vector<std::string>, std::string>> recoveries;
    void on_exogenous(const golem::Step&, const golem::ExogenousReport& r) override { outcomes.push_back(r.outcome); }
    void on_recovery(const golem::Step& s, const golem::ExogenousReport& r) override {
        recoveries[s.number] = {golem_test::texts(r.plan), r.next_program.to_string()};
    }
};

golem::Outcome scripted_run(const golem::Domain& domain, const char* exo_file, golem::MonitorOptions options,
                            Recorder& recorder) {
    golem::Monitor monitor(domain.default_program().value(), options);
    monitor.set_exogenous_source(std::make_shared<golem::ScriptedExogenous>(
        golem::ScriptedExogenous::from_file(domain, golem_test::source_path(exo_file))));
    monitor.add_observer(std::shared_ptr<golem::Observer>(&recorder, [](golem::Observer*) {}));
    return monitor.run();
}

}  // namespace

TEST_CASE("the coffee robot's interrupts react while the monitor repairs the task in progress", "[congolog]") {
    const auto domain = coffee_robot();
    for (const auto& [mode, evaluator] : kModesAndEvaluators) {
        INFO("mode " << golem::to_string(mode) << ", evaluator " << golem::to_string(evaluator));
        golem::MonitorOptions options = options_for(mode, evaluator);
        options.max_steps = 16;
        Recorder recorder;
        const golem::Outcome outcome = scripted_run(domain, kCoffeeExo, options, recorder);
        CHECK(outcome.status == golem::Status::Stopped);
        CHECK(outcome.steps == 16);
        CHECK_THAT(outcome.message, Catch::Contains("16 steps"));
        CHECK_TERMS(domain, golem_test::texts(outcome.situation.actions()), kCoffeeActions);

        REQUIRE(recorder.outcomes.size() >= 6);
        CHECK(recorder.outcomes[0] == golem::ExogenousOutcome::Irrelevant);  // a request
        CHECK(recorder.outcomes[3] == golem::ExogenousOutcome::Irrelevant);  // the battery: no task breaks
        CHECK(recorder.outcomes[4] == golem::ExogenousOutcome::Irrelevant);
        CHECK(recorder.outcomes[5] == golem::ExogenousOutcome::Recovered);
        REQUIRE(recorder.recoveries.size() == 1);
        REQUIRE(recorder.recoveries.count(6) == 1);
        CHECK_TERMS(domain, recorder.recoveries[6].first, {"open_door(o2)"});
        // The plan goes into the delivery's search block, not in front of
        // the whole program: the interrupts stay as they were.
        CHECK_THAT(recorder.recoveries[6].second, Catch::Contains("search(open_door(o2):nil:go(o2):give_coffee(o2))"));
        CHECK_THAT(recorder.recoveries[6].second, Catch::StartsWith("pconc("));
    }
}

TEST_CASE("the kitchen's concurrent dishes are repaired as the paper repairs a program", "[congolog]") {
    const auto domain = kitchen();
    for (const auto& [mode, evaluator] : kModesAndEvaluators) {
        INFO("mode " << golem::to_string(mode) << ", evaluator " << golem::to_string(evaluator));
        const golem::MonitorOptions options = options_for(mode, evaluator);
        Recorder recorder;
        const golem::Outcome outcome = scripted_run(domain, kKitchenExo, options, recorder);
        CHECK(outcome.status == golem::Status::Completed);
        CHECK(outcome.steps == 11);
        CHECK_TERMS(domain, golem_test::texts(outcome.situation.actions()), kKitchenActions);
        CHECK(outcome.situation.holds("dinner_ready"));
        REQUIRE(recorder.recoveries.size() == 2);
        CHECK_TERMS(domain, recorder.recoveries[1].first, {"put_back_pan(pasta)", "wash_pan", "take_pan(pasta)"});
        CHECK_TERM(domain, recorder.recoveries[1].second,
                   "(put_back_pan(pasta) : wash_pan : take_pan(pasta)) : "
                   "conc(nil : cook(pasta) : put_back_pan(pasta), prepare(soup)) : ?(dinner_ready)");
        CHECK_TERMS(domain, recorder.recoveries[6].first, {"wash_pan"});
        CHECK_TERM(domain, recorder.recoveries[6].second, "wash_pan : conc(nil, prepare(soup)) : ?(dinner_ready)");
    }
}

TEST_CASE("the CLI's text traces of the ConGolog domains", "[congolog][cli]") {
    SECTION("kitchen") {
        const auto result = golem_test::cli(
            "run " + golem_test::source_path("domains/kitchen/kitchen.pl") + " --exo " +
                golem_test::source_path(kKitchenExo),
            false);
        CHECK(result.status == 0);
        CHECK_THAT(result.out,
                   Catch::Contains("New program = (put_back_pan(pasta) : wash_pan : take_pan(pasta)) : "
                                   "conc(nil : cook(pasta) : put_back_pan(pasta),prepare(soup)) : ?(dinner_ready)\n"));
        CHECK_THAT(result.out, Catch::Contains("New program = wash_pan : conc(nil,prepare(soup)) : ?(dinner_ready)\n"));
        CHECK_THAT(result.out, Catch::Contains("Program completed after 11 steps.\n"));
    }
    SECTION("coffee robot") {
        const auto result = golem_test::cli(
            "run " + golem_test::source_path("domains/coffee_robot/coffee_robot.pl") + " --exo " +
                golem_test::source_path(kCoffeeExo) + " --max-steps 16",
            false);
        CHECK(result.status == 1);  // stopped: the program did not complete
        CHECK_THAT(result.out, Catch::Contains("Start recovering...\nNew program = pconc(search(nil) : "));
        CHECK_THAT(result.out, Catch::Contains("search(open_door(o2) : nil : go(o2) : give_coffee(o2))"));
        CHECK_THAT(result.out, Catch::EndsWith("Stopped: stopped after 16 steps (the step limit).\n"
                                               "Final situation: do(wait,do(wait,do(give_coffee(o3),do(go(o3),"
                                               "do(pickup_coffee,do(go(kitchen),do(give_coffee(o2),do(go(o2),"
                                               "do(open_door(o2),do(close_door(o2),do(charge,do(request_coffee(o3),"
                                               "do(go(dock),do(battery_drop,do(pickup_coffee,do(go(kitchen),"
                                               "do(request_coffee(o2),do(wait,s0))))))))))))))))))\n"));
    }
}

TEST_CASE("the coffee robot's JSONL trace ends stopped, and replays", "[congolog][cli]") {
    const auto domain = coffee_robot();
    const std::string trace_file = std::string(GOLEM_TEST_WORK_DIR) + "/coffee_robot.jsonl";
    const auto result = golem_test::cli("run " + golem_test::source_path("domains/coffee_robot/coffee_robot.pl") +
                                            " --exo " + golem_test::source_path(kCoffeeExo) +
                                            " --max-steps 16 --trace jsonl --trace-file " + trace_file,
                                        false);
    CHECK(result.status == 1);
    std::ifstream in(trace_file);
    std::string line;
    nlohmann::json start, end;
    std::size_t steps = 0, recoveries = 0;
    while (std::getline(in, line)) {
        const auto event = nlohmann::json::parse(line);
        if (event.at("event") == "start") start = event;
        if (event.at("event") == "step") ++steps;
        if (event.at("event") == "recovery") {
            ++recoveries;
            CHECK_TERMS(domain, event.at("plan").get<std::vector<std::string>>(), {"open_door(o2)"});
        }
        if (event.at("event") == "end") end = event;
    }
    CHECK(start.at("max_steps") == 16);
    CHECK(steps == 16);
    CHECK(recoveries == 1);
    CHECK(end.at("status") == "stopped");
    CHECK_TERMS(domain, end.at("situation").get<std::vector<std::string>>(), kCoffeeActions);

    const auto replayed = golem_test::cli("replay " + trace_file, true);
    CHECK(replayed.status == 0);
}

namespace {

std::string adversary_trace(const golem::Program& program, golem::MonitorOptions options, std::uint64_t seed) {
    return golem_test::trace_without_start(program, options, std::make_shared<golem::RandomAdversary>(seed, 0.4, 2));
}

std::size_t recoveries_in(const std::string& jsonl) {
    std::size_t count = 0;
    for (std::size_t at = 0; (at = jsonl.find("\"event\":\"recovery\"", at)) != std::string::npos; ++at) ++count;
    return count;
}

/// Seeded adversary runs of a domain's default program: the same trace
/// with the fast paths (native evaluator, fast recovery, complete
/// lookahead with its witnesses) as with the reference ones (the
/// regression evaluator, the listing's recovery and lookahead), and with
/// each fast path alone.  Returns how many recoveries the runs made (so
/// that the comparison is known to have compared some).
std::size_t compare_fast_and_reference(const golem::Domain& domain, std::uint64_t seeds, std::size_t max_steps) {
    const auto program = domain.default_program().value();
    golem::MonitorOptions fast;
    fast.max_steps = max_steps;
    golem::MonitorOptions reference = fast;
    reference.evaluator = golem::Evaluator::Regression;
    reference.recovery = golem::Recovery::Reference;
    reference.lookahead = golem::Lookahead::Reference;
    std::size_t recoveries = 0;
    for (const auto mode : {golem::Mode::Cautious, golem::Mode::Brave}) {
        fast.mode = reference.mode = mode;
        for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
            INFO("mode " << golem::to_string(mode) << ", seed " << seed);
            const std::string expected = adversary_trace(program, reference, seed);
            const std::string actual = adversary_trace(program, fast, seed);
            REQUIRE(actual == expected);
            golem::MonitorOptions native_only = reference;
            native_only.evaluator = golem::Evaluator::Native;
            REQUIRE(adversary_trace(program, native_only, seed) == expected);
            recoveries += recoveries_in(actual);
        }
    }
    return recoveries;
}

}  // namespace

TEST_CASE("fast and reference paths give the same traces on adversary runs of the coffee robot",
          "[congolog][differential]") {
    CHECK(compare_fast_and_reference(coffee_robot(), 25, 30) >= 5);
}

TEST_CASE("fast and reference paths give the same traces on adversary runs of the kitchen",
          "[congolog][differential]") {
    CHECK(compare_fast_and_reference(kitchen(), 40, 0) >= 5);
}

namespace {

/// The JSONL trace of a run of `program` (without its start event), as
/// lines of JSON.
std::vector<nlohmann::json> events(const golem::Program& program, std::shared_ptr<golem::ExogenousSource> source) {
    std::vector<nlohmann::json> out;
    std::istringstream lines(golem_test::trace_without_start(program, golem::MonitorOptions{}, std::move(source)));
    std::string line;
    while (std::getline(lines, line)) out.push_back(nlohmann::json::parse(line));
    return out;
}

/// Whether the trace of search(P) is the paper's trace of P: the same
/// events, each program of a step or recovery wrapped in search(...).
void same_but_wrapped(const std::vector<nlohmann::json>& paper, std::vector<nlohmann::json> searched) {
    REQUIRE(searched.size() == paper.size());
    for (std::size_t i = 0; i < paper.size(); ++i) {
        INFO("event " << i << ": " << paper[i].dump());
        const std::string kind = paper[i].at("event");
        if (kind == "step" || kind == "recovery") {
            REQUIRE(searched[i].at("program") == "search(" + paper[i].at("program").get<std::string>() + ")");
            searched[i]["program"] = paper[i].at("program");
        }
        REQUIRE(searched[i] == paper[i]);
    }
}

}  // namespace

TEST_CASE("one search block around a whole program is the paper's cautious monitor", "[congolog][paper]") {
    const auto blocks = golem_test::blocks();
    const auto paper = golem::Program::parse(blocks, "tower : ?(goal)");
    const auto searched = golem::Program::parse(blocks, "search(tower : ?(goal))");
    same_but_wrapped(events(paper, golem_test::paper_exogenous(blocks)),
                     events(searched, golem_test::paper_exogenous(blocks)));
    std::size_t recoveries = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        INFO("seed " << seed);
        const auto expected = events(paper, std::make_shared<golem::RandomAdversary>(seed, 0.35, 2));
        same_but_wrapped(expected, events(searched, std::make_shared<golem::RandomAdversary>(seed, 0.35, 2)));
        for (const auto& e : expected) recoveries += e.at("event") == "recovery" ? 1 : 0;
    }
    CHECK(recoveries >= 10);

    const auto kitchen_domain = kitchen();
    const auto dinner = golem::Program::parse(kitchen_domain, "dinner");
    const auto searched_dinner = golem::Program::parse(kitchen_domain, "search(dinner)");
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        INFO("kitchen seed " << seed);
        same_but_wrapped(events(dinner, std::make_shared<golem::RandomAdversary>(seed, 0.4, 1)),
                         events(searched_dinner, std::make_shared<golem::RandomAdversary>(seed, 0.4, 1)));
    }
}

TEST_CASE("a program that never ends: stopped at --max-steps, or stuck in cautious mode with a hint",
          "[congolog][cli]") {
    const std::string run =
        "run " + golem_test::source_path("domains/coffee_robot/coffee_robot.pl") +
        " --program 'prioritized_interrupts([interrupt(true, wait)])' --lookahead-inferences 10000 --max-steps 5";
    const auto brave = golem_test::cli(run + " --mode brave --trace jsonl", false);
    CHECK(brave.status == 1);
    CHECK_THAT(brave.out, Catch::Contains("\"status\":\"stopped\",\"situation\":[\"wait\",\"wait\",\"wait\",\"wait\","
                                          "\"wait\"],\"steps\":5,\"message\":\"stopped after 5 steps (the step limit)\""));
    // Without search blocks the whole program is guarded, as in the paper:
    // it never terminates, so the cautious interpreter has no step.
    const auto cautious = golem_test::cli(run, false);
    CHECK(cautious.status == 1);
    CHECK_THAT(cautious.out, Catch::Contains("Stuck: no step of the program leads to a terminating execution (its "
                                             "interrupts never end: put its tasks in search blocks"));
    CHECK(golem_test::cli(run + " --max-steps -1", false).status == 2);
}

TEST_CASE("a procedure written as a rule runs as the same procedure written as facts", "[congolog][procedures]") {
    // tidy(N) is a rule whose body depends on N (a search block for N > 0);
    // golem used to run proc/2 with unbound arguments to find procedures
    // and their search blocks, which such a rule cannot answer
    const auto rules = golem::Domain::load(golem_test::source_path("tests/domains/congolog/procedure_rules.pl"));
    const auto facts = golem::Domain::load(golem_test::source_path("tests/domains/congolog/procedure_facts.pl"));
    const auto trace = [](const golem::Domain& domain, const std::string& program,
                          const std::vector<std::string>& exogenous) {
        std::vector<golem::Program> script;
        for (const auto& text : exogenous) script.push_back(golem::Program::parse_exogenous(domain, text));
        return golem_test::trace_without_start(golem::Program::parse(domain, program), golem::MonitorOptions{},
                                               std::make_shared<golem::ScriptedExogenous>(std::move(script)));
    };
    // drop(x2) before the search block has started: no guard sees it (the
    // test of has(x2) after the block fails); drop(x1) inside the block:
    // the block is repaired
    const std::string before = "put(x2) : tidy(1) : ?(has(x2))";
    const std::string before_trace = trace(rules, before, {"drop(x2)"});
    CHECK(before_trace == trace(facts, before, {"drop(x2)"}));
    CHECK_THAT(before_trace, Catch::Contains("\"status\":\"stuck\""));
    CHECK(recoveries_in(before_trace) == 0);
    const std::string inside_trace = trace(rules, "both", {"drop(x1)"});
    CHECK(inside_trace == trace(facts, "both", {"drop(x1)"}));
    CHECK_THAT(inside_trace, Catch::Contains("\"program\":\"conc(search(put(x1):nil: ?(has(x1))),wait)\""));
    std::size_t recoveries = 0;
    for (const std::string program : {"both", "put(x2) : tidy(1) : ?(has(x2))", "tidy(0) : tidy(1)"}) {
        for (std::uint64_t seed = 1; seed <= 20; ++seed) {
            INFO(program << ", seed " << seed);
            const std::string expected = adversary_trace(golem::Program::parse(facts, program), golem::MonitorOptions{}, seed);
            REQUIRE(adversary_trace(golem::Program::parse(rules, program), golem::MonitorOptions{}, seed) == expected);
            recoveries += recoveries_in(expected);
        }
    }
    CHECK(recoveries >= 5);
}
