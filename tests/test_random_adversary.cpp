// RandomAdversary: seeded and reproducible; only possible actions of the
// domain's exogenous actions; rate and length respected.
#include <catch2/catch.hpp>

#include <memory>
#include <sstream>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

struct Exogenous : golem::Observer {
    std::vector<golem::ExogenousReport> reports;
    void on_exogenous(const golem::Step&, const golem::ExogenousReport& r) override { reports.push_back(r); }
};

std::string adversary_run(std::uint64_t seed, double rate, std::size_t length,
                          std::shared_ptr<Exogenous> seen = nullptr) {
    const auto blocks = golem_test::blocks();
    std::ostringstream trace;
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
    monitor.set_exogenous_source(std::make_shared<golem::RandomAdversary>(seed, rate, length));
    monitor.add_observer(std::make_shared<golem::JsonlTrace>(trace, "blocks"));
    if (seen) monitor.add_observer(seen);
    monitor.run();
    return trace.str();
}

}  // namespace

TEST_CASE("the same seed gives the same adversary run", "[adversary]") {
    for (std::uint64_t seed : {1u, 2u, 3u, 42u}) {
        INFO("seed " << seed);
        CHECK(adversary_run(seed, 0.5, 3) == adversary_run(seed, 0.5, 3));
    }
    CHECK(adversary_run(1, 0.5, 3) != adversary_run(2, 0.5, 3));
}

TEST_CASE("the adversary does only what is possible, within its length, at its rate", "[adversary]") {
    auto seen = std::make_shared<Exogenous>();
    for (std::uint64_t seed = 1; seed <= 5; ++seed) adversary_run(seed, 0.6, 2, seen);
    std::size_t acted = 0;
    for (const auto& r : seen->reports) {
        CHECK(r.outcome != golem::ExogenousOutcome::Impossible);
        CHECK(r.actions.size() <= 2);
        if (!r.program.is_no_op()) {
            ++acted;
            CHECK_FALSE(r.actions.empty());
        }
    }
    CHECK(acted > 0);
    CHECK(acted < seen->reports.size());

    auto quiet = std::make_shared<Exogenous>();
    adversary_run(7, 0.0, 3, quiet);
    for (const auto& r : quiet->reports) CHECK(r.program.is_no_op());
}

TEST_CASE("the adversary draws from the domain's exogenous actions only", "[adversary]") {
    const auto toy = golem_test::toy();
    // the toy world can only drop what was put down, or do a
    golem::Monitor monitor(golem::Program::parse(toy, "put(x1) : put(x2) : a : a"));
    monitor.set_exogenous_source(std::make_shared<golem::RandomAdversary>(11, 1.0, 3));
    auto seen = std::make_shared<Exogenous>();
    monitor.add_observer(seen);
    monitor.run();
    REQUIRE_FALSE(seen->reports.empty());
    for (const auto& r : seen->reports)
        for (const auto& a : r.actions) {
            const std::string text = a.to_string();
            CHECK((text == "a" || text.rfind("drop(", 0) == 0));
        }
}

TEST_CASE("bad adversary settings are refused", "[adversary][errors]") {
    CHECK_THROWS_AS(golem::RandomAdversary(1, 1.5, 3), golem::UsageError);
    CHECK_THROWS_AS(golem::RandomAdversary(1, 0.5, 0), golem::UsageError);
}
