// SIGINT and SIGTERM at any moment of a CLI run, and a trace that cannot
// be written (issues 11 and 18; docs/design.md, "Exit statuses"): every
// one ends with exit status 130 or 2, a message, and the trace finished
// in the situation the run really reached.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <sstream>

#include "support/prolog_test.hpp"

namespace {

const std::string kToy = golem_test::source_path("tests/domains/toy.pl");

std::string work_path(const std::string& name) { return std::string(GOLEM_TEST_WORK_DIR) + "/" + name; }

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<nlohmann::json> events(const std::string& path) {
    std::vector<nlohmann::json> out;
    std::istringstream lines(read_file(path));
    std::string line;
    while (std::getline(lines, line))
        if (!line.empty()) out.push_back(nlohmann::json::parse(line));
    return out;
}

/// Starts `arguments` in the background with stdout and stderr to files,
/// sends `signals` (a shell word list of kill arguments) `delay` seconds
/// after its trace shows `ready` (at once when empty: sanitizer builds
/// may take seconds to load), and answers the exit status.
int signalled_run(const std::string& arguments, const std::string& delay, const std::string& signals,
                  const std::string& out, const std::string& err, const std::string& input = "/dev/null",
                  const std::string& before = "", const std::string& ready = "") {
    const std::string wait_ready =
        ready.empty() ? "" : "for i in $(seq 600); do grep -qF '" + ready + "' " + out + " && break; sleep 0.1; done; ";
    const auto r = golem_test::run_command(before + std::string(GOLEM_CLI) + " " + arguments + " < " + input + " > " + out +
                                           " 2> " + err + " & pid=$!; " + wait_ready + "sleep " + delay +
                                           "; for s in " + signals + "; do kill -$s $pid 2>/dev/null; done; wait $pid; echo $?");
    return std::stoi(r.out);
}

}  // namespace

TEST_CASE("SIGINT while the domain loads ends golem with status 130 and a message", "[signals][cli]") {
    const std::string domain = work_path("many_facts.pl");
    {
        std::ofstream out(domain);
        out << "primitive_action(tick).\nposs(tick, _).\n";
        for (int i = 0; i < 200000; ++i) out << "object(o" << i << ").\n";
    }
    const std::string out = work_path("load-signal.out");
    const std::string err = work_path("load-signal.err");
    CHECK(signalled_run("check " + domain, "0.3", "INT", out, err) == 130);
    CHECK(read_file(err) == "golem: interrupted by SIGINT\n");
}

TEST_CASE("SIGINT at the interactive prompt stops the run at once", "[signals][cli]") {
    const std::string fifo = work_path("prompt.fifo");
    golem_test::run_command("rm -f " + fifo + "; mkfifo " + fifo);
    const std::string out = work_path("prompt-signal.out");
    const std::string err = work_path("prompt-signal.err");
    // a writer that keeps the prompt's input open and says nothing
    const std::string writer = "sleep 10 > " + fifo + " 2>/dev/null & ";
    CHECK(signalled_run("run " + kToy + " --interactive", "0.5", "INT", out, err, fifo, writer, ">Enter") == 130);
    // not interrupted, the read would end when the writer does, and the run complete (exit 0)
    const std::string trace = read_file(out);
    CHECK_THAT(trace, Catch::EndsWith(">Enter: an exogenous program or noOp if none occurs.\n"
                                      "Stopped: interrupted by SIGINT.\nFinal situation: do(a,s0)\n"));
    CHECK(read_file(err).empty());
}

TEST_CASE("three hundred SIGINTs are one request: the run ends once, with its trace", "[signals][cli]") {
    const std::string out = work_path("many-signals.jsonl");
    const std::string err = work_path("many-signals.err");
    const std::string signals = [] {
        std::string words;
        for (int i = 0; i < 300; ++i) words += "INT ";
        return words;
    }();
    CHECK(signalled_run("run " + kToy + " --mode brave --program 'while(true, a)' --trace jsonl", "0.5", signals, out,
                        err, "/dev/null", "", "\"step\"") == 130);
    const auto trace = events(out);
    REQUIRE(!trace.empty());
    CHECK(trace.back()["event"] == "end");
    CHECK(trace.back()["status"] == "stopped");
    CHECK(read_file(err).empty());
}

TEST_CASE("SIGTERM during a brave loop ends in the situation of the last step, with nothing on stderr",
          "[signals][cli]") {
    for (const char* delay : {"0.5", "1.1", "1.7"}) {
        INFO("after " << delay << " s");
        const std::string out = work_path("brave-term.jsonl");
        const std::string err = work_path("brave-term.err");
        CHECK(signalled_run("run " + kToy + " --mode brave --program 'while(true, a)' --trace jsonl", delay, "TERM",
                            out, err, "/dev/null", "", "\"step\"") == 130);
        const auto trace = events(out);
        REQUIRE(trace.size() >= 2);
        const auto& end = trace.back();
        CHECK(end["message"] == "interrupted by SIGTERM");
        std::size_t steps = 0;
        for (const auto& e : trace)
            if (e["event"] == "step") ++steps;
        CHECK(end["steps"] == steps);
        CHECK(end["situation"].size() == steps);  // one action a step, and no disturbance
        CHECK(read_file(err).empty());
    }
}

TEST_CASE("SIGINT while the monitor checks a disturbance ends where the step and the disturbance led",
          "[signals][cli]") {
    const std::string exo = work_path("twice.exo");
    std::ofstream(exo) << "a : a\n";
    const std::string out = work_path("checking-signal.jsonl");
    const std::string err = work_path("checking-signal.err");
    // the counter passes 2, so raise_to(2) never ends: the check runs until the signal
    CHECK(signalled_run("run " + kToy + " --exo " + exo + " --trace jsonl --recovery-nodes 0", "1", "INT", out, err,
                        "/dev/null", "", "\"step\"") == 130);
    const auto trace = events(out);
    REQUIRE(!trace.empty());
    CHECK(trace.back()["status"] == "stopped");
    CHECK(trace.back()["situation"] == nlohmann::json::array({"a", "a", "a"}));
}

TEST_CASE("a trace that cannot be written is an error on stderr with exit status 2", "[signals][cli][output]") {
    const std::string blocks = golem_test::source_path("domains/blocks/blocks.pl");
    const std::string paper = golem_test::source_path("domains/blocks/paper-5.2.exo");
    for (const char* trace : {"text", "jsonl"}) {
        INFO(trace);
        const std::string run = std::string(GOLEM_CLI) + " run " + blocks + " --exo " + paper + " --trace " + trace;
        const auto full = golem_test::run_command(run + " 2>&1 >/dev/full; echo \" $?\"");
        CHECK_THAT(full.out, Catch::Contains("golem: error: the trace could not be written (No space left on device)") &&
                                 Catch::EndsWith(" 2\n"));
        const auto closed = golem_test::run_command(run + " 2>&1 >&-; echo \" $?\"");
        CHECK_THAT(closed.out, Catch::Contains("golem: error: the trace could not be written") &&
                                   Catch::EndsWith(" 2\n"));
    }
}

TEST_CASE("a run with a trace file writes there the trace standard output would have had", "[cli][output]") {
    const std::string blocks = golem_test::source_path("domains/blocks/blocks.pl");
    const std::string paper = golem_test::source_path("domains/blocks/paper-5.2.exo");
    const std::string file = work_path("trace-file.txt");
    const auto to_stdout = golem_test::cli("run " + blocks + " --exo " + paper, false);
    const auto to_file = golem_test::cli("run " + blocks + " --exo " + paper + " --trace-file " + file, false);
    CHECK(to_file.status == 0);
    CHECK(to_file.out.empty());
    CHECK(read_file(file) == to_stdout.out);
    const auto unwritable = golem_test::cli("run " + blocks + " --trace-file /nonexistent/dir/trace.txt", true);
    CHECK(unwritable.status == 2);
    CHECK_THAT(unwritable.out, Catch::Contains("/nonexistent/dir/trace.txt: cannot write the trace file"));
}
