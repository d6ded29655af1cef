// Fast recovery and the complete lookahead (with the witnesses it reuses
// between steps) against the paper's listing, which searches afresh at
// every step: on 500 seeded random disturbance scenarios of the blocks
// world, and on the other domains, the same recovery plans, the same
// steps, the same final situation (the whole JSONL trace is the same).
#include <catch2/catch.hpp>

#include <fstream>
#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "golem/golem.hpp"
#include "native/store.hpp"
#include "support/prolog_test.hpp"

namespace {

std::string trace(const golem::Program& program, golem::Recovery recovery, golem::Lookahead lookahead,
                  std::uint64_t seed, double rate, std::size_t length,
                  golem::Evaluator evaluator = golem::Evaluator::Native) {
    golem::MonitorOptions options;
    options.recovery = recovery;
    options.lookahead = lookahead;
    options.evaluator = evaluator;
    golem::Monitor monitor(program, options);
    monitor.set_exogenous_source(std::make_shared<golem::RandomAdversary>(seed, rate, length));
    std::ostringstream out;
    monitor.add_observer(std::make_shared<golem::JsonlTrace>(out, "d"));
    monitor.run();
    const std::string all = out.str();
    return all.substr(all.find('\n') + 1);  // the start event names the options
}

/// How many recoveries of each length a trace shows.
void count_plans(const std::string& jsonl, std::map<std::size_t, std::size_t>& lengths) {
    std::size_t at = 0;
    while ((at = jsonl.find("\"plan\":[", at)) != std::string::npos) {
        const std::size_t end = jsonl.find(']', at);
        const std::string plan = jsonl.substr(at, end - at);
        std::size_t actions = 0;
        for (char c : plan) actions += c == '"' ? 1 : 0;
        ++lengths[(actions - 2) / 2];  // "plan" itself is two quotes
        at = end;
    }
}

void same_runs(const golem::Program& program, std::uint64_t first, std::uint64_t last, double rate, std::size_t length,
               std::map<std::size_t, std::size_t>& lengths, golem::Evaluator evaluator = golem::Evaluator::Native) {
    for (std::uint64_t seed = first; seed <= last; ++seed) {
        INFO("seed " << seed);
        const std::string listing =
            trace(program, golem::Recovery::Reference, golem::Lookahead::Reference, seed, rate, length, evaluator);
        const std::string fast =
            trace(program, golem::Recovery::Fast, golem::Lookahead::Complete, seed, rate, length, evaluator);
        REQUIRE(fast == listing);
        count_plans(fast, lengths);
    }
}

golem::Domain book(const std::string& name) {
    return golem::Domain::load(golem_test::source_path("tests/domains/book/" + name + ".pl"));
}

}  // namespace

TEST_CASE("fast recovery equals the listing on 500 blocks scenarios: seeds 1-125", "[recovery][differential]") {
    std::map<std::size_t, std::size_t> lengths;
    same_runs(golem::Program::parse(golem_test::blocks(), "tower : ?(goal)"), 1, 125, 0.45, 3, lengths);
    INFO("recoveries by length: 1: " << lengths[1] << ", 2: " << lengths[2] << ", 3: " << lengths[3]);
    // the scenarios need recoveries of every length up to 3
    CHECK(lengths[1] > 0);
    CHECK(lengths[2] > 0);
    CHECK(lengths[3] > 0);
}
TEST_CASE("fast recovery equals the listing on 500 blocks scenarios: seeds 126-250", "[recovery][differential]") {
    std::map<std::size_t, std::size_t> lengths;
    same_runs(golem::Program::parse(golem_test::blocks(), "tower : ?(goal)"), 126, 250, 0.45, 3, lengths);
    CHECK(lengths[1] + lengths[2] + lengths[3] > 0);
}
TEST_CASE("fast recovery equals the listing on 500 blocks scenarios: seeds 251-375", "[recovery][differential]") {
    std::map<std::size_t, std::size_t> lengths;
    same_runs(golem::Program::parse(golem_test::blocks(), "tower : ?(goal)"), 251, 375, 0.45, 3, lengths);
    CHECK(lengths[1] + lengths[2] + lengths[3] > 0);
}
TEST_CASE("fast recovery equals the listing on 500 blocks scenarios: seeds 376-500", "[recovery][differential]") {
    std::map<std::size_t, std::size_t> lengths;
    same_runs(golem::Program::parse(golem_test::blocks(), "tower : ?(goal)"), 376, 500, 0.45, 3, lengths);
    CHECK(lengths[1] + lengths[2] + lengths[3] > 0);
}

TEST_CASE("fast recovery equals the listing on the coffee domain", "[recovery][differential]") {
    const auto coffee = golem::Domain::load(golem_test::source_path("examples/04_your_domain/coffee.pl"));
    std::map<std::size_t, std::size_t> lengths;
    same_runs(*coffee.default_program(), 1, 100, 0.4, 2, lengths);
    CHECK(lengths[1] > 0);
}

TEST_CASE("fast recovery equals the listing on the toy domain", "[recovery][differential]") {
    const auto toy = golem_test::toy();
    std::map<std::size_t, std::size_t> lengths;
    same_runs(golem::Program::parse(toy, "put_two(x1, x2) : put(x3) : ?(all_down)"), 1, 100, 0.5, 2,
              lengths);
    CHECK(lengths[1] + lengths[2] > 0);
}

// The search identifies worlds by their facts and keeps three arguments
// of a fact in place (more go to the heap): facts of four arguments, with
// interchangeable boxes and places (tests/domains/wide/boxes.pl).
TEST_CASE("fast recovery equals the listing on a domain whose fluent has four arguments", "[recovery][differential]") {
    const auto boxes = golem::Domain::load(golem_test::source_path("tests/domains/wide/boxes.pl"));
    std::map<std::size_t, std::size_t> lengths;
    same_runs(*boxes.default_program(), 1, 60, 0.6, 3, lengths);
    CHECK(lengths[1] > 0);
    CHECK(lengths[2] > 0);
}

// Deep recoveries: after one of the steps of the line domain's
// program (tests/domains/line.pl: t1 walks from c0 to c4, blockers t2
// and t3 at home on c9 and c10), the world throws the blockers and t1 onto
// free cells; walking them back takes several steps, and more where one
// stands in another's way.  The disturbances whose tokens end three to
// five steps from where the program needs them, plans of up to five actions,
// the listing against fast recovery (GOLEM_TEST_DEEP_THROWS of them, spread
// over the rest, under the sanitizers).
TEST_CASE("fast recovery equals the listing on recoveries of depth 4 and 5", "[recovery][differential]") {
    const auto line = golem::Domain::load(golem_test::source_path("tests/domains/line.pl"));
    const auto program = *line.default_program();
    std::vector<std::vector<std::string>> scripts;  // one exogenous program per monitor call
    const int home2 = 9, home3 = 10, kStay = -1;     // kStay: not thrown
    for (int step = 1; step <= 4; ++step)
        for (int b2 = kStay; b2 <= 10; ++b2)
            for (int b3 = kStay; b3 <= 10; ++b3)
                for (int t1 = kStay; t1 <= 10; ++t1) {
                    const int at2 = b2 == kStay ? home2 : b2, at3 = b3 == kStay ? home3 : b3, at1 = t1 == kStay ? step : t1;
                    // thrown in this order (t2, t3, t1), each onto a cell free then
                    const bool possible = (b2 == kStay || (b2 != step && b2 != home2 && b2 != home3)) &&
                                          (b3 == kStay || (b3 != step && b3 != at2 && b3 != home3)) &&
                                          (t1 == kStay || (t1 != step && t1 != at2 && t1 != at3));
                    // how far the tokens are from where the rest of the program needs them, at least:
                    // t1 next to the next cell of its walk (or on c4 at the end), the blockers home
                    const int walk = step < 4 ? std::min(std::abs(at1 - step), std::abs(at1 - (step + 2))) : std::abs(at1 - 4);
                    const int away = walk + std::min(std::abs(at2 - home2) + std::abs(at3 - home3),
                                                     std::abs(at2 - home3) + std::abs(at3 - home2));
                    if (!possible || away < 3 || away > 5) continue;
                    std::string throws;
                    const auto add = [&](const char* token, int cell) {
                        if (cell == kStay) return;
                        throws += (throws.empty() ? "" : " : ") + std::string("throw(") + token + ", c" +
                                  std::to_string(cell) + ")";
                    };
                    add("t2", b2);
                    add("t3", b3);
                    add("t1", t1);
                    std::vector<std::string> script(static_cast<std::size_t>(step - 1), "noOp");
                    script.push_back(throws);
                    scripts.push_back(script);
                }
    std::size_t limit = GOLEM_TEST_DEEP_THROWS;  // 0: all of them
    if (limit > 0 && scripts.size() > limit) {     // every k-th of them
        std::vector<std::vector<std::string>> spread;
        for (std::size_t i = 0; spread.size() < limit; i += scripts.size() / limit) spread.push_back(scripts[i]);
        scripts = spread;
    }
    std::map<std::size_t, std::size_t> lengths;
    for (const auto& script : scripts) {
        INFO("disturbance after step " << script.size() << ": " << script.back());
        const auto run = [&](golem::Recovery recovery, golem::Lookahead lookahead) {
            golem::MonitorOptions options;
            options.recovery = recovery;
            options.lookahead = lookahead;
            options.max_recovery = 5;
            golem::Monitor monitor(program, options);
            std::vector<golem::Program> exogenous;
            for (const std::string& text : script) exogenous.push_back(golem::Program::parse_exogenous(line, text));
            monitor.set_exogenous_source(std::make_shared<golem::ScriptedExogenous>(std::move(exogenous)));
            std::ostringstream out;
            monitor.add_observer(std::make_shared<golem::JsonlTrace>(out, "d"));
            monitor.run();
            const std::string all = out.str();
            return all.substr(all.find('\n') + 1);
        };
        const std::string listing = run(golem::Recovery::Reference, golem::Lookahead::Reference);
        const std::string fast = run(golem::Recovery::Fast, golem::Lookahead::Complete);
        REQUIRE(fast == listing);
        count_plans(fast, lengths);
    }
    INFO(scripts.size() << " disturbances; plans of length 4: " << lengths[4] << ", of length 5: " << lengths[5]);
    CHECK(lengths[4] + lengths[5] >= (limit > 0 ? 1 : 200));
}

// Distractor blocks (no letters) are interchangeable, and the fast search
// counts worlds that differ only by a permutation of them once.  The plans
// it returns must still name the very blocks the listing's plans name.
TEST_CASE("fast recovery equals the listing with four more distractor blocks", "[recovery][differential]") {
    std::ifstream in(golem_test::source_path("domains/blocks/blocks.pl"));
    std::stringstream text;
    text << in.rdbuf();
    std::string domain = text.str();
    const std::string marker = "block(f).\n";
    domain.insert(domain.find(marker) + marker.size(), "block(d1). block(d2). block(d3). block(d4).\n");
    const std::string file = std::string(GOLEM_TEST_WORK_DIR) + "/blocks-with-distractors.pl";
    std::ofstream(file) << domain;
    const auto blocks18 = golem::Domain::load(file);
    std::map<std::size_t, std::size_t> lengths;
    same_runs(golem::Program::parse(blocks18, "tower : ?(goal)"), 1, 100, 0.45, 3, lengths);
    CHECK(lengths[1] > 0);
    CHECK(lengths[2] > 0);
}

// Domains in the style of Reiter's book: a planner whose pruning reads the
// last action (history-dependent, so recovery takes the listing's search
// and the lookahead identifies configurations by history), situation
// patterns, and if/while under pi; under both evaluators.
TEST_CASE("the complete lookahead and its witnesses equal the listing on the book-style planner",
          "[recovery][differential][book]") {
    const auto planner = book("small_planner");
    for (const auto evaluator : {golem::Evaluator::Native, golem::Evaluator::Regression}) {
        INFO(golem::to_string(evaluator));
        std::map<std::size_t, std::size_t> lengths;
        same_runs(golem::Program::parse(planner, "dfs(5)"), 1, 12, 0.3, 1, lengths, evaluator);
        same_runs(golem::Program::parse(planner, "bfs(5)"), 13, 16, 0.3, 1, lengths, evaluator);
        CHECK(lengths[1] > 0);
    }
}

TEST_CASE("fast recovery and the complete lookahead equal the listing on situation patterns and pi-bound tests",
          "[recovery][differential][book]") {
    const auto history = book("history");
    const auto lamps = book("lamps");
    for (const auto evaluator : {golem::Evaluator::Native, golem::Evaluator::Regression}) {
        INFO(golem::to_string(evaluator));
        std::map<std::size_t, std::size_t> lengths;
        same_runs(golem::Program::parse(history, "tour : twice : bad_move"), 1, 60, 0.5, 2, lengths, evaluator);
        same_runs(golem::Program::parse(lamps, "all_off : light_one : ?(neg(dark)) : all_off : ?(dark)"), 1, 60, 0.5, 2,
                  lengths, evaluator);
        same_runs(*book("styles").default_program(), 1, 60, 0.5, 1, lengths, evaluator);
        CHECK(lengths[1] > 0);
    }
}

// Another style (tests/domains/wires/wires.pl): lamps in a list, axioms
// with do(A, S) in their heads and not/1, a fluent of one lamp and one of
// two; l3 to l7 interchangeable.
TEST_CASE("fast recovery equals the listing on lamps in a list, with not/1 and do(A, S) in the heads",
          "[recovery][differential][symmetry]") {
    const auto wires = golem::Domain::load(golem_test::source_path("tests/domains/wires/wires.pl"));
    CHECK(golem_test::solutions(wires, "C", "golem_symmetry:static_classes(" + wires.module() + ", C)") ==
          std::vector<std::string>{"[[l3,l4,l5,l6,l7]]"});
    std::map<std::size_t, std::size_t> lengths;
    same_runs(*wires.default_program(), 1, 60, 0.5, 3, lengths);
    CHECK(lengths[1] > 0);
    CHECK(lengths[2] > 0);
}

// The blocks world spelled otherwise (tests/domains/spellings/): its
// letters computed from the blocks' names, or its blocks in a list.
// Which blocks are interchangeable must come from what the static
// predicates answer, so the fast search still finds the listing's plans.
TEST_CASE("fast recovery equals the listing on blocks worlds whose letters are computed or whose blocks are listed",
          "[recovery][differential][symmetry]") {
    for (const char* spelling : {"computed_letters", "listed_blocks"}) {
        INFO(spelling);
        const auto domain =
            golem::Domain::load(golem_test::source_path(std::string("tests/domains/spellings/") + spelling + ".pl"));
        std::map<std::size_t, std::size_t> lengths;
        same_runs(golem::Program::parse(domain, "tower : ?(goal)"), 1, 100, 0.45, 3, lengths);
        CHECK(lengths[1] > 0);
        CHECK(lengths[2] > 0);
    }
}

// A world's members are ordered by their signatures' hashes, and by the
// signatures themselves where two different ones share a hash: a path
// that 64-bit hashes almost never take.  Here every hash is the same, so
// every world with two different signatures in a class takes it.
TEST_CASE("fast recovery equals the listing when every two signatures share a hash",
          "[recovery][differential][symmetry]") {
    const golem::native::SignatureHashesCollide collide;
    const std::size_t before = golem::native_store_statistics().signature_collisions;
    std::map<std::size_t, std::size_t> lengths;
    same_runs(golem::Program::parse(golem_test::blocks(), "tower : ?(goal)"), 1, 125, 0.45, 3, lengths);
    const auto wires = golem::Domain::load(golem_test::source_path("tests/domains/wires/wires.pl"));
    same_runs(*wires.default_program(), 1, 30, 0.5, 3, lengths);
    CHECK(lengths[1] > 0);
    CHECK(lengths[2] > 0);
    CHECK(lengths[3] > 0);
    CHECK(golem::native_store_statistics().signature_collisions > before);
}

// Ordered either way, a world's members are named alike in worlds that
// differ by a swap, so a search meets as many worlds.
TEST_CASE("a recovery meets as many worlds when every two signatures share a hash", "[recovery][symmetry]") {
    const golem::Domain& blocks = golem_test::blocks();
    const auto program = golem::Program::parse(blocks, "?(true) : move(o2,m2) : pi(b3, ?(r(b3)) : move(b3, o2))");
    const auto tower = golem::Program::parse(blocks, "move(a1,o2) : move(r1,a1) : move(r2,r1) : move(i1,r2)");
    const auto worlds_met = [&] {
        const auto before = golem::native_store_statistics(true);
        golem::MonitorOptions options;
        options.max_recovery = 4;
        golem::Monitor monitor(program, options);
        monitor.set_exogenous_source(std::make_shared<golem::ScriptedExogenous>(std::vector<golem::Program>{tower}));
        CHECK(monitor.run().status == golem::Status::Completed);
        const auto after = golem::native_store_statistics(true);
        return std::make_pair(after.created_nodes - before.created_nodes, after.unmade_failures - before.unmade_failures);
    };
    worlds_met();  // the first search of the domain leaves what its actions' preconditions answered for later ones
    const auto by_hashes = worlds_met();
    INFO("situations made and worlds failed unmade: " << by_hashes.first << ", " << by_hashes.second);
    const std::size_t collisions = golem::native_store_statistics().signature_collisions;
    std::pair<std::size_t, std::size_t> by_signatures;
    {
        const golem::native::SignatureHashesCollide collide;
        by_signatures = worlds_met();
    }
    CHECK(golem::native_store_statistics().signature_collisions > collisions);
    CHECK(by_hashes.second > 1000);  // the depth-4 search tested many worlds
    INFO("with every hash the same: " << by_signatures.first << ", " << by_signatures.second);
    CHECK(by_signatures == by_hashes);
}
