// Every runaway ends with a reason (issue 11, "Runaways that never end"):
// a fluent or procedure that loops, a pi over objects without end, a
// declaration that loops under golem check, the reference recovery
// past its budgets.  Each stops at a budget with a message naming it.
#include <catch2/catch.hpp>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

const std::string kLoops = golem_test::source_path("tests/domains/runaway/loops.pl");

}  // namespace

TEST_CASE("a fluent or procedure that loops, or a pi test without end, stops at the step's inference budget",
          "[runaway][budget]") {
    const golem::Domain domain = golem::Domain::load(kLoops);
    for (const golem::Mode mode : {golem::Mode::Cautious, golem::Mode::Brave}) {
        for (const char* text : {"?(ready) : tick", "p", "ping : tick", "tick : p"}) {
            INFO(golem::to_string(mode) << ": " << text);
            golem::MonitorOptions options;
            options.mode = mode;
            options.lookahead_inferences = 200000;
            golem::Monitor monitor(golem::Program::parse(domain, text), options);
            const golem::Outcome outcome = monitor.run();
            CHECK(outcome.status == golem::Status::BudgetExhausted);
            CHECK_THAT(outcome.message, Catch::Contains("did not end within the inference budget of 200000"));
        }
    }
    golem::MonitorOptions options;
    options.lookahead_inferences = 200000;
    golem::Monitor monitor(golem::Program::parse(domain, "pi(n, ?(natural(n)) : ?(n < 0)) : tick"), options);
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::BudgetExhausted);
    CHECK_THAT(outcome.message, Catch::Contains("inference budget"));
}

TEST_CASE("procedures that can call themselves before any step are warned of when the domain loads",
          "[runaway][domain]") {
    const golem::Domain domain = golem::Domain::load(kLoops);
    std::string warnings;
    for (const auto& w : domain.warnings()) warnings += w + "\n";
    CHECK_THAT(warnings, Catch::Contains("loops.pl:14: procedure p/0 can call itself before any action or test (p/0 -> p/0)"));
    CHECK_THAT(warnings, Catch::Contains("loops.pl:15: procedure ping/0 can call itself before any action or test "
                                         "(ping/0 -> pong/0 -> ping/0)"));
    // recursion after a step is how loops are written: no warning
    CHECK_THAT(warnings, !Catch::Contains("tick"));
    for (const char* file : {"domains/blocks/blocks.pl", "domains/planner/planner.pl", "tests/domains/toy.pl"}) {
        INFO(file);
        for (const auto& w : golem::Domain::load(golem_test::source_path(file)).warnings())
            CHECK_THAT(w, !Catch::Contains("can call itself"));
    }
}

TEST_CASE("a declaration that loops is a load error naming it, not a check without end", "[runaway][domain]") {
    const auto e = golem_test::load_error("tests/domains/runaway/looping_declaration.pl");
    CHECK_THAT(e.problem(), Catch::Contains("primitive_action/1 did not answer within 10,000,000 inferences"));
    const auto r = golem_test::cli("check " + golem_test::source_path("tests/domains/runaway/looping_declaration.pl"),
                                   true);
    CHECK(r.status == 2);
}

TEST_CASE("the reference recovery keeps to the node and time budgets", "[runaway][budget][recovery]") {
    const auto blocks = golem_test::blocks();
    for (const bool by_time : {false, true}) {
        INFO((by_time ? "seconds" : "nodes"));
        golem::MonitorOptions options;
        options.recovery = golem::Recovery::Reference;
        if (by_time)
            options.recovery_seconds = 1e-9;
        else
            options.recovery_nodes = 5;
        golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"), options);
        monitor.set_exogenous_source(golem_test::paper_exogenous(blocks));
        const golem::Outcome outcome = monitor.run();
        CHECK(outcome.status == golem::Status::BudgetExhausted);
        CHECK_THAT(outcome.message, Catch::Contains(by_time ? "time budget" : "node budget of 5"));
    }
}

TEST_CASE("a cyclic default program is an error, under golem check and golem run", "[runaway][program]") {
    const std::string file = golem_test::source_path("tests/domains/runaway/cyclic_default_program.pl");
    for (const char* command : {"check ", "run "}) {
        INFO(command);
        const auto r = golem_test::cli(command + file, true);
        CHECK(r.status == 2);
        CHECK_THAT(r.out, Catch::Contains("the program is a cyclic term"));
    }
}
