// The golem CLI's contract (docs/design.md, "The run contract"): options,
// exit statuses, located errors, text and JSONL traces.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "support/prolog_test.hpp"

namespace {

const std::string kBlocks = golem_test::source_path("domains/blocks/blocks.pl");
const std::string kPaperExo = golem_test::source_path("domains/blocks/paper-5.2.exo");

nlohmann::json last_event(const std::string& jsonl) {
    std::istringstream lines(jsonl);
    std::string line;
    std::string last;
    while (std::getline(lines, line))
        if (!line.empty()) last = line;
    return nlohmann::json::parse(last);
}

}  // namespace

TEST_CASE("run --help documents every option", "[cli]") {
    const auto r = golem_test::cli("run --help", false);
    CHECK(r.status == 0);
    for (const char* option : {"--program", "--mode", "--exo", "--interactive", "--evaluator", "--trace", "--max-recovery"})
        CHECK(r.out.find(option) != std::string::npos);
}

TEST_CASE("the paper's run completes with exit status 0 and prints the paper's trace", "[cli]") {
    const auto r = golem_test::cli("run " + kBlocks + " --exo " + kPaperExo, false);
    CHECK(r.status == 0);
    for (const char* line : {"Program state = (nil : pi(b1,", "Current situation: s0",
                             ">Enter: an exogenous program or noOp if none occurs.",
                             "No recovery necessary. Proceeding with the next step of program.",
                             "Start recovering...", "New program = moveToTable(r2) : (nil : move(m2,e1)"})
        CHECK(r.out.find(line) != std::string::npos);
}

TEST_CASE("stuck and unrecoverable runs exit with status 1", "[cli]") {
    const auto stuck = golem_test::cli("run " + kBlocks + " --mode brave --trace jsonl", false);
    CHECK(stuck.status == 1);
    CHECK(last_event(stuck.out).at("status") == "stuck");

    const auto unrecoverable = golem_test::cli("run " + kBlocks + " --exo " + kPaperExo + " --max-recovery 1 --trace jsonl", false);
    CHECK(unrecoverable.status == 1);
    const auto end = last_event(unrecoverable.out);
    CHECK(end.at("status") == "unrecoverable");
    CHECK(end.at("steps") == 5);  // the third disturbance needs 3 actions
}

TEST_CASE("bad usage exits with status 2", "[cli][errors]") {
    CHECK(golem_test::cli("", false).status == 2);
    CHECK(golem_test::cli("run", false).status == 2);
    CHECK(golem_test::cli("run " + kBlocks + " --mode reckless", false).status == 2);
    CHECK(golem_test::cli("run " + kBlocks + " --trace xml", false).status == 2);
    CHECK(golem_test::cli("run " + kBlocks + " --exo " + kPaperExo + " --interactive", false).status == 2);
    CHECK(golem_test::cli("run " + kBlocks + " --max-recovery -1", false).status == 2);
}

TEST_CASE("bad input exits with status 2 and names the file and line", "[cli][errors]") {
    const auto missing = golem_test::cli("run /no/such/domain.pl", true);
    CHECK(missing.status == 2);
    CHECK(missing.out.find("/no/such/domain.pl: no such domain file") != std::string::npos);

    const auto syntax = golem_test::cli("run " + golem_test::source_path("tests/domains/bad/syntax_error.pl"), true);
    CHECK(syntax.status == 2);
    CHECK(syntax.out.find("syntax_error.pl:3: Syntax error") != std::string::npos);

    const auto exo = golem_test::cli("run " + kBlocks + " --exo " + golem_test::source_path("tests/data/syntax_error_line3.exo"), true);
    CHECK(exo.status == 2);
    CHECK(exo.out.find("syntax_error_line3.exo:3:") != std::string::npos);
    CHECK(exo.out.find("Program state") == std::string::npos);  // checked before the run starts

    const auto unknown = golem_test::cli("run " + kBlocks + " --exo " + golem_test::source_path("tests/data/unknown_action_line4.exo"), true);
    CHECK(unknown.status == 2);
    CHECK(unknown.out.find("unknown_action_line4.exo:4: unknown exogenous action: fly(r1)") != std::string::npos);

    const auto program = golem_test::cli("run " + kBlocks + " --program 'tower : ?(goal' ", true);
    CHECK(program.status == 2);
    CHECK(program.out.find("--program: Syntax error") != std::string::npos);
}

TEST_CASE("the interactive prompt asks at the paper's prompt and reads one program per line", "[cli]") {
    const auto r = golem_test::run_command("printf 'move(f,e1)\\nmove(r1 r2)\\nnoOp.\\n' | " + std::string(GOLEM_CLI) +
                                           " run " + kBlocks + " --interactive 2>/dev/null");
    CHECK(r.status == 0);
    CHECK(r.out.find(">Enter: an exogenous program or noOp if none occurs.") != std::string::npos);
    CHECK(r.out.find("New program = moveToTable(f) : ") != std::string::npos);
    CHECK(r.out.find("Refused: Syntax error") != std::string::npos);
}

TEST_CASE("check reports a good domain and program", "[cli]") {
    const auto r = golem_test::cli("check " + kBlocks + " --program 'tower : ?(goal)' --exo " + kPaperExo, false);
    CHECK(r.status == 0);
    CHECK(r.out.find(": ok") != std::string::npos);
}

// Domain warnings come once, in golem's located form: the fluent pre-scan
// that reads the file before it loads must not print Prolog's own.
TEST_CASE("a domain warning is reported once and in golem's form", "[cli][errors]") {
    const std::string file = std::string(GOLEM_TEST_WORK_DIR) + "/bad-utf8.pl";
    std::ofstream(file, std::ios::binary) << "primitive_action(go).\nposs(go, _) :- true. % caf\xe9\n"
                                             "fluent(at).\nat(s0).\nat(do(_, S)) :- at(S).\n";
    const auto r = golem_test::cli("check " + file, true);
    CHECK(r.status == 0);
    INFO(r.out);
    CHECK(r.out.find("warning: " + file) != std::string::npos);
    CHECK(r.out.find("Illegal UTF-8") != std::string::npos);
    CHECK(r.out.find("Warning:") == std::string::npos);
}

TEST_CASE("an adversary run can be replayed from its trace with --exo", "[cli][adversary]") {
    const auto adversary = golem_test::cli("run " + kBlocks + " --adversary 5 --adversary-rate 0.6 --adversary-length 2 --trace jsonl", false);
    REQUIRE(adversary.status <= 1);
    // the exogenous events, one per monitor call, become an exogenous file
    std::string exo_lines;
    std::string without_start;
    std::istringstream lines(adversary.out);
    std::string line;
    std::size_t acted = 0;
    while (std::getline(lines, line)) {
        const auto event = nlohmann::json::parse(line);
        if (event.at("event") == "exogenous") {
            exo_lines += event.at("program").get<std::string>() + "\n";
            if (event.at("program") != "noOp") ++acted;
        }
        if (event.at("event") != "start") without_start += line + "\n";
    }
    CHECK(acted > 0);
    const std::string exo_file = std::string(GOLEM_TEST_WORK_DIR) + "/adversary-5.exo";
    {
        std::ofstream out(exo_file);
        out << exo_lines;
    }
    const auto replay = golem_test::cli("run " + kBlocks + " --exo " + exo_file + " --trace jsonl", false);
    CHECK(replay.status == adversary.status);
    std::string replay_without_start;
    std::istringstream replay_lines(replay.out);
    while (std::getline(replay_lines, line))
        if (nlohmann::json::parse(line).at("event") != "start") replay_without_start += line + "\n";
    CHECK(replay_without_start == without_start);
}
