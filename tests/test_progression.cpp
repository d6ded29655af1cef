// Domains whose axioms the native evaluator cannot progress are found
// when they load, with the fluent and the reason; they still run with
// the regression evaluator.
#include <catch2/catch.hpp>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {
golem::Domain not_progressable(const std::string& name) {
    return golem::Domain::load(golem_test::source_path("tests/domains/not_progressable/" + name + ".pl"));
}
std::string problem_of(const golem::Domain& d) { return d.native_problem().value_or("(none)"); }
}  // namespace

TEST_CASE("the shipped domains can all be progressed", "[progression]") {
    CHECK_FALSE(golem_test::blocks().native_problem());
    CHECK_FALSE(golem_test::toy().native_problem());
    CHECK_FALSE(golem::Domain::load(golem_test::source_path("examples/04_your_domain/coffee.pl")).native_problem());
}

TEST_CASE("a negation before anything binds its variable is not range-restricted", "[progression]") {
    const auto d = not_progressable("negation_first");
    const std::string why = problem_of(d);
    CHECK(why.find("fluent clear/1") != std::string::npos);
    CHECK(why.find("line 8") != std::string::npos);
    CHECK(why.find("negated") != std::string::npos);
    bool warned = false;
    for (const auto& w : d.warnings()) warned = warned || w.find("regression evaluator only") != std::string::npos;
    CHECK(warned);
}

TEST_CASE("a fluent clause for a variable situation is not an axiom of the paper's form", "[progression]") {
    const std::string why = problem_of(not_progressable("variable_situation"));
    CHECK(why.find("fluent holding/0") != std::string::npos);
    CHECK(why.find("situation argument is a variable") != std::string::npos);
}

TEST_CASE("an axiom that asks about another situation than its predecessor", "[progression]") {
    const std::string why = problem_of(not_progressable("other_situation"));
    CHECK(why.find("fluent lit/1") != std::string::npos);
    CHECK(why.find("not about its predecessor") != std::string::npos);
}

TEST_CASE("an initial clause with an unbound argument gives atoms that are not ground", "[progression]") {
    const std::string why = problem_of(not_progressable("unbound_initial"));
    CHECK(why.find("fluent at/1") != std::string::npos);
    CHECK(why.find("not ground") != std::string::npos);
}

TEST_CASE("such a domain runs with regression and refuses the native evaluator", "[progression]") {
    const auto d = not_progressable("negation_first");
    const auto program = golem::Program::parse(d, "cover(a) : ?(neg(clear(a)) & clear(b))");
    golem::MonitorOptions native;
    CHECK_THROWS_AS(golem::Monitor(program, native), golem::UsageError);
    golem::MonitorOptions regression;
    regression.evaluator = golem::Evaluator::Regression;
    CHECK(golem::Monitor(program, regression).run().status == golem::Status::Completed);

    const auto cli = golem_test::run_command(std::string(GOLEM_CLI) + " run " +
                                             golem_test::source_path("tests/domains/not_progressable/negation_first.pl") +
                                             " --program 'cover(a)' --trace jsonl 2>/dev/null");
    CHECK(cli.status == 0);
    CHECK(cli.out.find("\"evaluator\":\"regression\"") != std::string::npos);
    const auto refused = golem_test::run_command(
        std::string(GOLEM_CLI) + " run " + golem_test::source_path("tests/domains/not_progressable/negation_first.pl") +
        " --program 'cover(a)' --evaluator native 2>&1");
    CHECK(refused.status == 2);
    CHECK(refused.out.find("fluent clear/1") != std::string::npos);
}
