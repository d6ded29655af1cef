// Interchangeable objects (prolog/golem/symmetry.pl) come from what the
// domain's static predicates answer, not from how they are spelled: the
// blocks world with its letters computed from the blocks' names, or with
// its blocks in a list, searches exactly as few worlds as
// domains/blocks/blocks.pl does (issue 13).  That the counts would differ
// without the symmetry is checked against a spelling that tells every
// block apart.  That the plans stay the listing's is
// tests/test_recovery_differential.cpp's business.
#include <catch2/catch.hpp>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

struct Searched {
    std::string trace;              ///< the JSONL trace, but its start event
    std::size_t situations = 0;     ///< situations made in the native store
};

/// Seeded adversary runs of `tower : ?(goal)` with fast recovery; the
/// situations they made, together.
Searched runs(const golem::Domain& domain, std::uint64_t first, std::uint64_t last) {
    Searched searched;
    const auto program = golem::Program::parse(domain, "tower : ?(goal)");
    for (std::uint64_t seed = first; seed <= last; ++seed) {
        golem::Monitor monitor(program, golem::MonitorOptions{});
        monitor.set_exogenous_source(std::make_shared<golem::RandomAdversary>(seed, 0.45, 3));
        std::ostringstream out;
        monitor.add_observer(std::make_shared<golem::JsonlTrace>(out, "d"));
        const auto before = golem::native_store_statistics(false).created_nodes;
        monitor.run();
        searched.situations += golem::native_store_statistics(false).created_nodes - before;
        const std::string all = out.str();
        searched.trace += all.substr(all.find('\n') + 1);
    }
    return searched;
}

golem::Domain spelling(const std::string& name) {
    return golem::Domain::load(golem_test::source_path("tests/domains/spellings/" + name + ".pl"));
}

}  // namespace

TEST_CASE("the blocks world spelled with computed letters or listed blocks searches as few worlds as blocks.pl",
          "[symmetry]") {
    const Searched paper = runs(golem_test::blocks(), 1, 40);
    const Searched computed = runs(spelling("computed_letters"), 1, 40);
    const Searched listed = runs(spelling("listed_blocks"), 1, 40);
    CHECK(computed.trace == paper.trace);
    CHECK(listed.trace == paper.trace);
    CHECK(computed.situations == paper.situations);
    CHECK(listed.situations == paper.situations);

    // A predicate the theory mentions (in a procedure the program never
    // calls) that gives every block its own weight: no two blocks are
    // interchangeable, the same runs make more situations.
    std::ifstream in(golem_test::source_path("domains/blocks/blocks.pl"));
    std::stringstream text;
    text << in.rdbuf();
    std::string weighed = text.str();
    const char* blocks[] = {"r1", "r2", "o1", "o2", "o3", "m1", "m2", "e1", "a1", "i1", "i2", "s1", "n", "f"};
    int weight = 0;
    for (const char* b : blocks) weighed += "weight(" + std::string(b) + ", " + std::to_string(++weight) + ").\n";
    weighed += "proc(weigh, pi(b, ?(weight(b, 1)) : moveToTable(b))).\n";
    const std::string file = std::string(GOLEM_TEST_WORK_DIR) + "/blocks-weighed.pl";
    std::ofstream(file) << weighed;
    const Searched apart = runs(golem::Domain::load(file), 1, 40);
    CHECK(apart.trace == paper.trace);
    CHECK(apart.situations > paper.situations);
}
