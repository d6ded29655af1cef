// The native evaluator means exactly what the regression evaluator (the
// paper's) means: the same solutions, in the same order, for every fluent
// query and every precondition on seeded random histories; the same JSONL
// traces for the paper's run and for random adversary runs.
#include <catch2/catch.hpp>

#include <memory>
#include <sstream>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

// Histories of up to 16 actions: regression's cost grows with the square
// of the history here (clear/2 regresses through on/3 at every step), so
// longer ones would make the suite slow without testing anything new.
constexpr int kBlocksLength = 16;

void check_agreement(const golem::Domain& domain, int first_seed, int count, int max_length) {
    std::string report;
    const bool agree = golem_test::evaluators_agree(domain, first_seed, count, max_length, report);
    INFO(report);
    CHECK(agree);
}

/// The JSONL trace of a run, without the start event (which names the
/// evaluator).
std::string trace_of(const golem::Program& program, golem::Evaluator evaluator,
                     std::shared_ptr<golem::ExogenousSource> source, std::size_t max_recovery = 3) {
    golem::MonitorOptions options;
    options.evaluator = evaluator;
    options.max_recovery = max_recovery;
    return golem_test::trace_without_start(program, options, std::move(source));
}

}  // namespace

TEST_CASE("native and regression agree on 1000 random blocks histories: seeds 1-250", "[native][differential]") {
    check_agreement(golem_test::blocks(), 1, 250, kBlocksLength);
}
TEST_CASE("native and regression agree on 1000 random blocks histories: seeds 251-500", "[native][differential]") {
    check_agreement(golem_test::blocks(), 251, 250, kBlocksLength);
}
TEST_CASE("native and regression agree on 1000 random blocks histories: seeds 501-750", "[native][differential]") {
    check_agreement(golem_test::blocks(), 501, 250, kBlocksLength);
}
TEST_CASE("native and regression agree on 1000 random blocks histories: seeds 751-1000", "[native][differential]") {
    check_agreement(golem_test::blocks(), 751, 250, kBlocksLength);
}

TEST_CASE("native and regression agree on 1000 random histories of the toy domain", "[native][differential]") {
    check_agreement(golem_test::toy(), 1, 1000, 25);
}

TEST_CASE("native and regression agree on 1000 random histories of the coffee domain", "[native][differential]") {
    check_agreement(golem::Domain::load(golem_test::source_path("examples/04_your_domain/coffee.pl")), 1, 1000, 25);
}

namespace {

// A situation asked a ground atom before its fluents' atoms are known, its
// parent's being known, answers by running the axioms for that atom alone
// (as a recovery search's tested worlds are asked): the same answers.
void check_atoms_first(const golem::Domain& domain, int count, int max_length) {
    const auto before = golem::native_store_statistics();
    std::string report;
    const bool agree = golem_test::evaluators_agree(domain, 1, count, max_length, report, "atoms_first");
    const std::size_t probed = golem::native_store_statistics().probed_atoms - before.probed_atoms;
    INFO(report << "; " << probed << " atoms answered by their axioms alone");
    CHECK(agree);
    CHECK(probed >= static_cast<std::size_t>(count));  // the path under test ran
}

}  // namespace

TEST_CASE("a ground atom answered by its axioms alone is what regression answers, on five domains",
          "[native][differential][probes]") {
    check_atoms_first(golem_test::blocks(), 300, kBlocksLength);
    check_atoms_first(golem_test::toy(), 300, 25);
    check_atoms_first(golem::Domain::load(golem_test::source_path("examples/04_your_domain/coffee.pl")), 300, 25);
    check_atoms_first(golem::Domain::load(golem_test::source_path("tests/domains/book/lamps.pl")), 300, 25);
    check_atoms_first(golem::Domain::load(golem_test::source_path("tests/domains/book/styles.pl")), 300, 25);
}

TEST_CASE("an axiom's frame carried over in C++ gives what regression answers, in every form the analysis takes",
          "[native][differential][frames]") {
    // tests/domains/frames/frames.pl: guards with constants and with a
    // variable twice, \+ and not/1, no guard, integers, no arguments,
    // compound atoms and actions (these run the whole axiom), effects in
    // a clause of their own, effects run only for the actions they test
    // first and effects run for any action, and two axioms without a frame
    const auto frames = golem::Domain::load(golem_test::source_path("tests/domains/frames/frames.pl"));
    REQUIRE_FALSE(frames.native_problem());
    const auto before = golem::native_store_statistics();
    check_agreement(frames, 1, 600, 20);
    std::string report;
    CHECK(golem_test::evaluators_agree(frames, 601, 400, 20, report, "atoms_first"));
    INFO(report);
    const std::size_t framed = golem::native_store_statistics().framed_lists - before.framed_lists;
    INFO(framed << " lists carried over by their frames");
    CHECK(framed >= 1000);  // the path under test ran
    // and the blocks world's three axioms all have frames
    const auto blocks_before = golem::native_store_statistics();
    check_agreement(golem_test::blocks(), 1, 20, kBlocksLength);
    CHECK(golem::native_store_statistics().framed_lists - blocks_before.framed_lists >= 3 * 20);
}

TEST_CASE("the Section 5.2 trace is the same under both evaluators", "[native][paper]") {
    const auto blocks = golem_test::blocks();
    const auto program = golem::Program::parse(blocks, "tower : ?(goal)");
    auto exo = [&] { return golem_test::paper_exogenous(blocks); };
    const std::string native = trace_of(program, golem::Evaluator::Native, exo());
    CHECK(native == trace_of(program, golem::Evaluator::Regression, exo()));
    CHECK(native.find("\"plan\":[\"moveToTable(r2)\",\"moveToTable(r1)\",\"moveToTable(a1)\"]") != std::string::npos);
}

namespace {
void check_adversary_runs(std::uint64_t first, std::uint64_t last) {
    const auto blocks = golem_test::blocks();
    const auto program = golem::Program::parse(blocks, "tower : ?(goal)");
    for (std::uint64_t seed = first; seed <= last; ++seed) {
        INFO("seed " << seed);
        const std::string native =
            trace_of(program, golem::Evaluator::Native, std::make_shared<golem::RandomAdversary>(seed, 0.35, 2), 2);
        const std::string regression = trace_of(program, golem::Evaluator::Regression,
                                                std::make_shared<golem::RandomAdversary>(seed, 0.35, 2), 2);
        REQUIRE(native == regression);
    }
}
}  // namespace

TEST_CASE("200 random adversary runs give the same trace under both evaluators: seeds 1-50", "[native][adversary]") {
    check_adversary_runs(1, 50);
}
TEST_CASE("200 random adversary runs give the same trace under both evaluators: seeds 51-100", "[native][adversary]") {
    check_adversary_runs(51, 100);
}
TEST_CASE("200 random adversary runs give the same trace under both evaluators: seeds 101-150", "[native][adversary]") {
    check_adversary_runs(101, 150);
}
TEST_CASE("200 random adversary runs give the same trace under both evaluators: seeds 151-200", "[native][adversary]") {
    check_adversary_runs(151, 200);
}

// The frames' effects run only for the actions they test first
// (golem_frame_axioms:effect_actions/2), tried on domains of other
// styles than the ones it was built with: Knowledge in Action's mail
// robot (\+ A = P guards; letter_at's effects a disjunction of two
// actions, then a fluent of the situation), and lamps in a list with
// not/1 and do(A, S) in the heads.
TEST_CASE("native and regression agree in other styles where a frame's effects run for some actions only",
          "[native][differential][frames]") {
    for (const char* file : {"tests/domains/mail/mail_delivery.pl", "tests/domains/wires/wires.pl"}) {
        INFO(file);
        const auto domain = golem::Domain::load(golem_test::source_path(file));
        REQUIRE_FALSE(domain.native_problem());
        const auto before = golem::native_store_statistics();
        check_agreement(domain, 1, 400, 25);
        CHECK(golem::native_store_statistics().framed_lists - before.framed_lists >= 400);  // the frames ran
    }
}
