// golem replay: a recorded JSONL trace re-runs with its exogenous programs
// and options, and every event comes out the same; a changed or cut
// trace is reported as such.  (tests/replay_runs.sh does 1,000 runs.)
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "support/prolog_test.hpp"

namespace {

const std::string kBlocks = golem_test::source_path("domains/blocks/blocks.pl");

std::string work_file(const std::string& name) { return std::string(GOLEM_TEST_WORK_DIR) + "/" + name; }

}  // namespace

TEST_CASE("seeded adversary runs replay identically", "[replay]") {
    for (int seed = 1; seed <= GOLEM_TEST_REPLAY_SEEDS; ++seed) {
        INFO("seed " << seed);
        const std::string trace = work_file("replay-" + std::to_string(seed) + ".jsonl");
        const auto recorded = golem_test::run_command(std::string(GOLEM_CLI) + " run " + kBlocks + " --adversary " +
                                                      std::to_string(seed) + " --adversary-rate 0.5 --trace jsonl > " +
                                                      trace + " 2>/dev/null; echo $?");
        REQUIRE(recorded.out.rfind("0", 0) == 0);  // completed
        const auto replayed = golem_test::cli("replay " + trace, true);
        CHECK(replayed.status == 0);
        CHECK(replayed.out.find("all the same") != std::string::npos);
    }
}

TEST_CASE("a replay that comes out differently names the first event that differs", "[replay]") {
    const std::string trace = work_file("replay-paper.jsonl");
    golem_test::run_command(std::string(GOLEM_CLI) + " run " + kBlocks + " --exo " +
                            golem_test::source_path("domains/blocks/paper-5.2.exo") + " --trace jsonl > " + trace);
    // the recorded second recovery claims a different plan
    std::ifstream in(trace);
    std::stringstream text;
    text << in.rdbuf();
    std::string changed = text.str();
    const std::string plan = "\"plan\":[\"moveToTable(r2)\",\"moveToTable(r1)\",\"moveToTable(a1)\"]";
    REQUIRE(changed.find(plan) != std::string::npos);
    changed.replace(changed.find(plan), plan.size(), "\"plan\":[\"moveToTable(r2)\",\"moveToTable(a1)\"]");
    std::ofstream(work_file("replay-changed.jsonl")) << changed;
    const auto r = golem_test::cli("replay " + work_file("replay-changed.jsonl"), true);
    CHECK(r.status == 1);
    CHECK(r.out.find("differs") != std::string::npos);
    CHECK(r.out.find("recorded:") != std::string::npos);
}

TEST_CASE("a trace cut short by a killed run replays up to where it ends", "[replay]") {
    const std::string trace = work_file("replay-paper-full.jsonl");
    golem_test::run_command(std::string(GOLEM_CLI) + " run " + kBlocks + " --exo " +
                            golem_test::source_path("domains/blocks/paper-5.2.exo") + " --trace jsonl > " + trace);
    std::ifstream in(trace);
    std::string line, cut;
    for (int i = 0; i < 12 && std::getline(in, line); ++i) cut += line + "\n";
    cut += line.substr(0, line.size() / 2);  // a half-written last line
    std::ofstream(work_file("replay-cut.jsonl")) << cut;
    const auto r = golem_test::cli("replay " + work_file("replay-cut.jsonl"), true);
    CHECK(r.status == 0);
    CHECK(r.out.find("replayed 11 events: all the same") != std::string::npos);
}

TEST_CASE("replaying something that is not a trace is an error naming the line", "[replay][bad-input]") {
    std::ofstream(work_file("not-a-trace.jsonl")) << "{\"event\":\"start\"}\nnot json\n{\"event\":\"end\"}\n";
    const auto r = golem_test::cli("replay " + work_file("not-a-trace.jsonl"), true);
    CHECK(r.status == 2);
    CHECK(r.out.find("not-a-trace.jsonl:2: not a JSON event") != std::string::npos);
    CHECK(golem_test::cli("replay /no/such/trace.jsonl", true).status == 2);
}

TEST_CASE("a trace whose start event names an unknown mode or evaluator is refused, naming the line and field",
          "[replay][bad-input]") {
    const std::string trace = work_file("replay-unknown-mode.jsonl");
    golem_test::run_command(std::string(GOLEM_CLI) + " run " + kBlocks + " --trace jsonl > " + trace);
    for (const char* from : {"\"mode\":\"cautious\"", "\"evaluator\":\"native\"", "\"max_recovery\":3"}) {
        INFO(from);
        const std::string edited = work_file("replay-edited.jsonl");
        const std::string to = std::string(from).find("mode") != std::string::npos        ? "\"mode\":\"reckless\""
                               : std::string(from).find("evaluator") != std::string::npos ? "\"evaluator\":\"magic\""
                                                                                           : "\"max_recovery\":-3";
        golem_test::run_command("sed 's/" + std::string(from) + "/" + to + "/' " + trace + " > " + edited);
        const auto r = golem_test::cli("replay " + edited, true);
        CHECK(r.status == 2);
        CHECK(r.out.find(edited + ":1:") != std::string::npos);
        CHECK(r.out.find(std::string(from).substr(1, std::string(from).find('"', 1) - 1)) != std::string::npos);
    }
}

TEST_CASE("replay --domain replays a recorded run against an edited copy of its domain", "[replay]") {
    const std::string trace = work_file("replay-domain.jsonl");
    golem_test::run_command(std::string(GOLEM_CLI) + " run " + kBlocks + " --exo " +
                            golem_test::source_path("domains/blocks/paper-5.2.exo") + " --trace jsonl --world > " +
                            trace);
    const std::string blocks = golem_test::file_text(kBlocks);
    const std::string copy = work_file("blocks-copy.pl");
    std::ofstream(copy) << blocks << "\n% an edit that changes nothing the run reads\nunused_fact(1).\n";
    const auto same = golem_test::cli("replay " + trace + " --domain " + copy, true);
    CHECK(same.status == 0);
    CHECK_THAT(same.out, Catch::Contains("all the same"));

    // an edit that the run notices: one more block on the table
    std::ofstream(copy) << blocks << "\n:- discontiguous block/1.\nblock(z).\n";
    const auto differs = golem_test::cli("replay " + trace + " --domain " + copy, true);
    CHECK(differs.status == 1);
    CHECK_THAT(differs.out, Catch::Contains("the world at the start differs"));
    CHECK(golem_test::cli("replay " + trace + " --domain /no/such/domain.pl", true).status == 2);
}
