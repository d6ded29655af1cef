// The bad-input matrix (docs/robustness.md): each bad input gets a typed
// error or an exit status, a message naming the file, line and problem,
// and the process goes on working.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <vector>
#include <sstream>
#include <thread>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

const std::string kBlocks = golem_test::source_path("domains/blocks/blocks.pl");

}  // namespace

TEST_CASE("a directory given as the domain is refused", "[bad-input][domain]") {
    const auto e = golem_test::load_error("tests/domains");
    CHECK(e.problem() == "is a directory, not a domain file");
}

TEST_CASE("an unreadable domain file is refused", "[bad-input][domain]") {
    const std::string file = std::string(GOLEM_TEST_WORK_DIR) + "/unreadable.pl";
    std::ofstream(file) << "primitive_action(a).\nposs(a, _).\n";
    REQUIRE(chmod(file.c_str(), 0) == 0);
    if (geteuid() == 0) {
        WARN("running as root: every file is readable, so this case cannot be checked here");
        CHECK_NOTHROW(golem::Domain::load(file));
    } else {
        try {
            golem::Domain::load(file);
            FAIL("no LoadError");
        } catch (const golem::LoadError& e) {
            CHECK(e.problem().find("permission denied") != std::string::npos);
        }
    }
}

TEST_CASE("a clause that calls an undefined predicate is refused when the domain loads", "[bad-input][domain]") {
    const auto e = golem_test::load_error("tests/domains/bad/undefined_call.pl");
    CHECK(e.line() == 5);
    CHECK(e.problem().find("checked_twice/1") != std::string::npos);
    CHECK(e.problem().find("not defined") != std::string::npos);
}

TEST_CASE("a clause the sandbox cannot finish proving safe is refused, naming it, in seconds", "[bad-input][domain]") {
    // at/3 calls itself with an ever larger argument: the sandbox's proof
    // never ended (found by the domain fuzzer; the load hung with 1.2 GB)
    const auto e = golem_test::load_error("tests/domains/bad/growing_recursion.pl");
    CHECK(e.line() == 5);
    CHECK(e.problem().find("at/3 could not be shown safe") != std::string::npos);
    CHECK(e.problem().find("did not end within 200,000 inferences") != std::string::npos);
}

TEST_CASE("a fluent declared by a rule is refused when the domain loads, naming the clause", "[bad-input][domain]") {
    // (it used to pass the load's checks and then raise an instantiation
    // error naming no file when golem listed the domain's fluents)
    const auto e = golem_test::load_error("tests/domains/bad/fluent_rule.pl");
    CHECK(e.line() == 3);
    CHECK(e.problem().find("fluent/1 declares a fluent by its pattern, as a fact") != std::string::npos);
}

TEST_CASE("a directive that would run code is refused when the domain loads", "[bad-input][domain]") {
    const auto e = golem_test::load_error("tests/domains/bad/forbidden_directive.pl");
    CHECK(e.line() == 3);
    CHECK(e.problem().find("not allowed in a domain file") != std::string::npos);
}

TEST_CASE("an exogenous program that cannot happen is refused with the action and precondition", "[bad-input][exogenous]") {
    const auto blocks = golem_test::blocks();
    auto queue = std::make_shared<golem::QueueExogenous>();
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"), golem::MonitorOptions{});
    monitor.set_exogenous_source(queue);
    queue->push(blocks, "move(a1,r1) : move(e1,e1)");
    const golem::StepResult first = monitor.step();
    REQUIRE(first.exogenous);
    CHECK(first.exogenous->outcome == golem::ExogenousOutcome::Impossible);
    CHECK(first.exogenous->reason == "move(e1,e1) is not possible: e1\\=e1 fails");
    CHECK(first.exogenous->next_situation == first.step->situation);  // the model is left as it was
    queue->push(blocks, "move(a1,o2) : move(o2,m1)");
    const golem::StepResult second = monitor.step();
    CHECK(second.exogenous->reason == "move(o2,m1) is not possible: clear(o2) does not hold");
    CHECK(second.status == golem::Status::Running);  // and the run goes on
    CHECK(monitor.run().status == golem::Status::Completed);
}

TEST_CASE("a negation with unbound variables (floundering) is an error naming the condition", "[bad-input][program]") {
    const auto toy = golem_test::toy();
    // a quantifier of the condition itself: seen when the program is read
    CHECK_THROWS_WITH(golem::Program::parse(toy, "?(some(p, neg(has(p))))"),
                      Catch::Contains("the condition some(p,neg(has(p))) would flounder: neg(has(p))"));
    // a pi variable that no test has bound: seen when the step asks it
    golem::Monitor monitor(golem::Program::parse(toy, "pi(p, ?(neg(has(p))))"));
    try {
        monitor.run();
        FAIL("no error");
    } catch (const golem::ProgramError& e) {
        CHECK(std::string(e.what()).find("neg(has(_") != std::string::npos);
        CHECK(std::string(e.what()).find("unbound variables") != std::string::npos);
    }
    // with a generator the same question has an answer
    golem::Monitor bound(golem::Program::parse(toy, "?(some(p, item(p) & neg(has(p))))"));
    CHECK(bound.run().status == golem::Status::Completed);
    const auto cli =
        golem_test::cli("run " + golem_test::source_path("tests/domains/toy.pl") + " --program 'pi(p, ?(neg(has(p))))'",
                        true);
    CHECK(cli.status == 2);
    CHECK(cli.out.find("negates an atom with unbound variables") != std::string::npos);
}

TEST_CASE("programs cannot run code: shell, halt, assertz, other modules", "[bad-input][injection]") {
    const auto blocks = golem_test::blocks();
    const std::string marker = std::string(GOLEM_TEST_WORK_DIR) + "/golem-injected";
    std::remove(marker.c_str());
    const std::vector<std::string> programs{"?(shell('touch " + marker + "'))",
                                            "?(halt)",
                                            "?(assertz(block(z)))",
                                            "?(goal & system:shell('touch " + marker + "'))",
                                            "?(call(shell, 'touch " + marker + "'))",
                                            "pi(x, ?(x) : nil)"};
    for (const std::string& program : programs) {
        INFO(program);
        CHECK_THROWS_AS(golem::Program::parse(blocks, program), golem::ProgramError);
        const auto cli = golem_test::cli("run " + kBlocks + " --program \"" + program + "\"", true);
        CHECK(cli.status == 2);
        CHECK(cli.out.find("--program:") != std::string::npos);
    }
    // as exogenous programs, from a queue and from the prompt
    golem::QueueExogenous queue;
    CHECK_THROWS_AS(queue.push(blocks, "shell('touch " + marker + "')"), golem::ExogenousError);
    CHECK_THROWS_AS(queue.push(blocks, "?(halt) : move(r1,r2)"), golem::ExogenousError);
    std::istringstream in("?(shell('touch " + marker + "'))\nmove(r1,r2)\n");
    std::ostringstream out;
    golem::InteractiveExogenous prompt(in, out);
    golem::Monitor probe(golem::Program::parse(blocks, "nil"));
    CHECK_TERM(blocks, prompt.next(blocks, probe.situation(), 1).to_string(), "move(r1,r2)");
    CHECK(out.str().find("Refused:") != std::string::npos);
    std::ifstream injected(marker);
    CHECK_FALSE(injected.good());  // nothing ran
}

TEST_CASE("a stack overflow is caught and the next monitor runs normally", "[bad-input][runaway]") {
    const auto toy = golem_test::toy();
    // 64 MB rather than the default 1 GB: the same overflow, reached sooner (a minute and a half
    // under ThreadSanitizer with 1 GB)
    const golem_test::StackLimit smaller(64LL * 1024 * 1024);
    golem::MonitorOptions listing;
    listing.lookahead = golem::Lookahead::Reference;  // the paper's Do: depth-first without end
    golem::Monitor runaway(golem::Program::parse(toy, "while(true, a)"), listing);
    CHECK_THROWS_WITH(runaway.run(), Catch::Contains("Stack limit"));
    CHECK(runaway.status() == golem::Status::Failed);
    golem::Monitor next(golem::Program::parse(golem_test::blocks(), "tower : ?(goal)"));
    CHECK(next.run().status == golem::Status::Completed);
}

// Left alone, the searches below run for minutes (10^9 inferences); a
// stop must cut them short.  The bound is loose, as a ThreadSanitizer
// build takes over a second just to finish the trace and exit.
TEST_CASE("request_stop interrupts a long search promptly", "[bad-input][stop]") {
    const auto toy = golem_test::toy();
    golem::MonitorOptions endless;
    endless.lookahead_inferences = 1000000000;  // the depth-first lookahead runs on ...
    endless.recovery_nodes = 0;
    golem::Monitor monitor(golem::Program::parse(toy, "while(true, a)"), endless);
    std::optional<golem::Outcome> outcome;
    std::thread runner([&] { outcome = monitor.run(); });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const auto asked = std::chrono::steady_clock::now();
    monitor.request_stop("enough");
    runner.join();
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
    REQUIRE(outcome);
    CHECK(outcome->status == golem::Status::Stopped);
    CHECK(outcome->message == "enough");
    CHECK(took < 10.0);
    golem::Monitor next(golem::Program::parse(golem_test::blocks(), "tower : ?(goal)"));
    CHECK(next.run().status == golem::Status::Completed);
}

TEST_CASE("SIGINT stops the CLI promptly with the trace complete and exit status 130", "[bad-input][stop][cli]") {
    const std::string trace = std::string(GOLEM_TEST_WORK_DIR) + "/interrupted.jsonl";
    const std::string command = std::string(GOLEM_CLI) + " run " + golem_test::source_path("tests/domains/toy.pl") +
                                " --program 'while(true, a)' --trace jsonl --recovery-nodes 0"
                                " --lookahead-inferences 1000000000 > " + trace + " 2>/dev/null & pid=$!;"
                                // once the run has begun (its first step's lookahead never ends; a
                                // signal while the domain loads ends golem with no trace: another
                                // test), which a sanitized build on a busy machine may take more
                                // than a second to reach
                                " for i in $(seq 600); do grep -q '\"event\":\"start\"' " + trace +
                                " && break; sleep 0.1; done; sleep 0.2;"
                                " start=$(date +%s%N); kill -INT $pid; wait $pid; status=$?;"
                                " echo $status $(( ($(date +%s%N) - start) / 1000000 ))";
    const auto r = golem_test::run_command(command);
    std::istringstream result(r.out);
    int status = 0;
    long milliseconds = 0;
    result >> status >> milliseconds;
    CHECK(status == 130);
    CHECK(milliseconds < 10000);
    std::ifstream in(trace);
    std::string line, last;
    while (std::getline(in, line)) last = line;
    CHECK(last.find("\"event\":\"end\"") != std::string::npos);
    CHECK(last.find("\"status\":\"stopped\"") != std::string::npos);
    CHECK(last.find("interrupted by SIGINT") != std::string::npos);
}
