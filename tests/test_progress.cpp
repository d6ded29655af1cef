// A search that runs longer than a second says how far it has got: to the
// observers (Observer::on_search_progress), and on stderr when stderr is a
// terminal, nothing otherwise.  The search is the recovery of
// tests/domains/switches/switches.pl after a reset: 14 switches to toggle
// back on, a breadth-first search over 2^14 worlds (about 2.5 s here; with
// 13 switches fast recovery came to take about a second, and sometimes
// said nothing).
#include <catch2/catch.hpp>

#include <memory>
#include <vector>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

const std::string kSwitches = golem_test::source_path("tests/domains/switches/switches.pl");
const std::string kReset = golem_test::source_path("tests/domains/switches/reset.exo");

struct ProgressLog : golem::Observer {
    std::vector<golem::SearchProgress> seen;
    void on_search_progress(const golem::SearchProgress& p) override { seen.push_back(p); }
};

}  // namespace

TEST_CASE("a long recovery tells the observers how far it has got", "[progress]") {
    const auto domain = golem::Domain::load(kSwitches);
    golem::MonitorOptions options;
    options.max_recovery = 14;
    golem::Monitor monitor(*domain.default_program(), options);
    monitor.set_exogenous_source(
        std::make_shared<golem::ScriptedExogenous>(golem::ScriptedExogenous::from_file(domain, kReset)));
    auto log = std::make_shared<ProgressLog>();
    monitor.add_observer(log);
    CHECK(monitor.run().status == golem::Status::Completed);
    REQUIRE_FALSE(log->seen.empty());
    std::size_t tested = 0;
    for (const auto& p : log->seen) {
        CHECK(p.search == golem::SearchProgress::Search::Recovery);
        CHECK(p.seconds >= 1.0);  // nothing is said of a search in its first second
        CHECK(p.depth >= 1);
        CHECK(p.depth <= 14);
        CHECK(p.tested > tested);
        tested = p.tested;
    }
}

TEST_CASE("golem run shows a long search's progress on a terminal, and clears it", "[progress][cli]") {
    // script(1) gives the run a terminal; its output is what the terminal showed
    const auto r = golem_test::run_command("script -qec \"" + std::string(GOLEM_CLI) + " run " + kSwitches + " --exo " +
                                           kReset + " --max-recovery 14 --quiet\" /dev/null");
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("\rrecovering: "));
    CHECK_THAT(r.out, Catch::Contains(" worlds tested, plans of length "));
    CHECK_THAT(r.out, Catch::Contains("\r\033[Kcompleted after 16 steps"));
}

TEST_CASE("golem run says nothing of progress where stderr is not a terminal", "[progress][cli]") {
    const auto r = golem_test::cli("run " + kSwitches + " --exo " + kReset + " --max-recovery 14 --quiet", true);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::StartsWith("completed after 16 steps\n"));
    CHECK_THAT(r.out, !Catch::Contains("recovering"));
}
