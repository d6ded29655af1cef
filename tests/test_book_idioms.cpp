// Golog as Reiter's Knowledge in Action writes it: predicates that take
// situations apart, not/1, if and while under pi, zero-arity facts,
// arithmetic and "any primitive action" in tests, and a planner in the
// book's style, each meaning the same under both evaluators.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

golem::Domain book(const std::string& name) {
    return golem::Domain::load(golem_test::source_path("tests/domains/book/" + name + ".pl"));
}

golem::MonitorOptions with_evaluator(golem::Evaluator evaluator) {
    golem::MonitorOptions options;
    options.evaluator = evaluator;
    return options;
}

std::string problem_of(const std::string& relative) {
    return golem::Domain::load(golem_test::source_path(relative)).native_problem().value_or("(none)");
}

}  // namespace

TEST_CASE("a defined fluent with a do(A, S) head holds under native as under regression", "[book][native]") {
    const auto history = book("history");
    CHECK_FALSE(history.native_problem());
    for (const auto evaluator : {golem::Evaluator::Native, golem::Evaluator::Regression}) {
        INFO(golem::to_string(evaluator));
        golem::Monitor monitor(golem::Program::parse(history, "move(u, w) : ?(bad)"), with_evaluator(evaluator));
        const auto outcome = monitor.run();
        CHECK(outcome.status == golem::Status::Completed);
        CHECK(outcome.situation.to_string() == "do(move(u,w),s0)");
    }
}

TEST_CASE("nested do patterns, s0 heads, body unifications and a last-action helper read native situations",
          "[book][native]") {
    const auto history = book("history");
    for (const auto evaluator : {golem::Evaluator::Native, golem::Evaluator::Regression}) {
        INFO(golem::to_string(evaluator));
        for (const char* text : {"twice", "tour", "?(fresh) : toggle : ?(neg(fresh) & started)",
                                 "move(u, w) : move(w, u) : move(u, w)"}) {
            INFO(text);
            golem::Monitor monitor(golem::Program::parse(history, text), with_evaluator(evaluator));
            CHECK(monitor.run().status == golem::Status::Completed);
        }
        // the same move twice in a row is not possible (last_action/2 in poss)
        golem::Monitor repeat(golem::Program::parse(history, "move(u, w) : move(u, w)"), with_evaluator(evaluator));
        CHECK(repeat.run().status == golem::Status::Stuck);
    }
}

TEST_CASE("native and regression agree on random histories of domains in the book's style",
          "[book][native][differential]") {
    for (const char* name : {"history", "lamps", "small_planner", "styles"}) {
        INFO(name);
        std::string report;
        const bool agree = golem_test::evaluators_agree(book(name), 1, 300, 20, report);
        INFO(report);
        CHECK(agree);
    }
}

TEST_CASE("a clause that compares situations with == keeps its domain on regression, naming the clause",
          "[book][progression]") {
    const std::string why = problem_of("tests/domains/not_progressable/compares_situation.pl");
    CHECK(why.find("poss/2") != std::string::npos);
    CHECK(why.find("line 5") != std::string::npos);
    CHECK(why.find("==") != std::string::npos);
}

TEST_CASE("not/1 is a negation to the progressability check, as \\+ is", "[book][progression]") {
    const std::string why = problem_of("tests/domains/not_progressable/not_first.pl");
    CHECK(why.find("fluent clear/1") != std::string::npos);
    CHECK(why.find("line 8") != std::string::npos);
    CHECK(why.find("negated (in not(") != std::string::npos);
}

TEST_CASE("if under pi takes its then-branch once for each binding of its test", "[book][transitions]") {
    const auto lamps = book("lamps");
    // lamps 1 and 2 are on, lamp 0 is off
    CHECK_TERMS(lamps, golem_test::solutions(lamps, "S1", "trans(pi(n, if(on(n), mark(n), nil)), s0, _, S1, Ctx)"),
                {"do(mark(1),s0)", "do(mark(2),s0)"});
    // no binding makes the test true: the else-branch, with n still free
    CHECK_TERMS(lamps,
                golem_test::solutions(lamps, "S1", "trans(pi(n, if(on(n) & n = 0, mark(n), up(2))), s0, _, S1, Ctx)"),
                {});
    CHECK_TERMS(lamps, golem_test::solutions(lamps, "S1", "trans(pi(n, if(on(n) & n = 0, mark(n), up(n))), s0, _, S1, Ctx)"),
                {"do(up(0),s0)"});
    CHECK_TERMS(lamps, golem_test::solutions(lamps, "yes", "final(pi(n, if(on(n) & n = 0, mark(n), nil)), s0, Ctx)"),
                {"yes"});
    // a ground condition is the listing's if-then-else
    CHECK_TERMS(lamps, golem_test::solutions(lamps, "S1", "trans(if(on(0), mark(0), mark(1)), s0, _, S1, Ctx)"),
                {"do(mark(1),s0)"});
}

TEST_CASE("while under pi binds its test, and the binding stays for the rest of the loop", "[book][transitions]") {
    const auto lamps = book("lamps");
    CHECK_TERMS(lamps,
                golem_test::solutions(lamps, "P1-S1", "trans(pi(n, while(on(n), down(n))), s0, P1, S1, Ctx)"),
                {"(nil : while(on(1), down(1))) - do(down(1),s0)", "(nil : while(on(2), down(2))) - do(down(2),s0)"});
    // the loop ends when its own lamp is off, though another one is on
    golem::Monitor monitor(golem::Program::parse(lamps, "pi(n, while(on(n), down(n)))"));
    const auto outcome = monitor.run();
    CHECK(outcome.status == golem::Status::Completed);
    CHECK(outcome.situation.to_string() == "do(down(1),s0)");
    // with no binding the loop is final and takes no step
    CHECK_TERMS(lamps, golem_test::solutions(lamps, "yes", "final(pi(n, while(on(n) & n = 0, up(n))), s0, Ctx)"),
                {"yes"});
    CHECK_TERMS(lamps, golem_test::solutions(lamps, "S1", "trans(pi(n, while(on(n) & n = 0, up(n))), s0, _, S1, Ctx)"),
                {});
}

TEST_CASE("a negation over a free pi variable in if is still the floundering error", "[book][transitions]") {
    const auto lamps = book("lamps");
    golem::Monitor monitor(golem::Program::parse(lamps, "pi(n, if(neg(on(n)), up(n), nil))"));
    CHECK_THROWS_WITH(monitor.run(), Catch::Contains("negates an atom with unbound variables"));
}

TEST_CASE("programs with if and while under pi run alike under both evaluators", "[book][native]") {
    const auto lamps = book("lamps");
    for (const char* text : {"all_off : ?(dark)", "light_one : light_one : all_off",
                             "pi(n, if(on(n), down(n) : up(n), mark(n))) : pi(m, while(on(m), down(m)))"}) {
        INFO(text);
        const auto program = golem::Program::parse(lamps, text);
        const auto source = std::make_shared<golem::NoExogenous>();
        CHECK(golem_test::trace_without_start(program, with_evaluator(golem::Evaluator::Native), source) ==
              golem_test::trace_without_start(program, with_evaluator(golem::Evaluator::Regression), source));
    }
}

TEST_CASE("facts and rules without arguments load and can be tested", "[book][loading]") {
    const auto domain = golem::Domain::load(golem_test::source_path("tests/domains/zero_arity.pl"));
    golem::Monitor monitor(*domain.default_program());
    CHECK(monitor.run().status == golem::Status::Completed);
}

TEST_CASE("tests may use arithmetic, membership and between/3, and nothing with side effects", "[book][programs]") {
    const auto planner = book("small_planner");
    for (const char* text : {"pi(m, ?(m is 1 + 1) : ?(m =:= 2))", "?(member(a, [a, b]) & memberchk(b, [a, b]))",
                             "pi(n, ?(between(1, 3, n)) : ?(n > 2))", "?(2 =< 3 & a \\= b)",
                             "pi(a, ?(primitive_action(a)) : a)", "pi(a, ?(exogenous_action(a)) : a)"}) {
        INFO(text);
        CHECK_NOTHROW(golem::Program::parse(planner, text));
    }
    for (const char* text : {"?(shell(ls))", "?(assertz(block(z)))", "?(format(\"x\"))", "?(call(true))",
                             "?(retract(block(a)))"}) {
        INFO(text);
        CHECK_THROWS_AS(golem::Program::parse(planner, text), golem::ProgramError);
    }
}

TEST_CASE("a pi variable used as a program executes the action its test binds", "[book][programs]") {
    const auto lamps = book("lamps");
    golem::Monitor monitor(golem::Program::parse(lamps, "pi(a, ?(primitive_action(a)) : a) : ?(neg(on(1)))"));
    const auto outcome = monitor.run();
    CHECK(outcome.status == golem::Status::Completed);
    CHECK(outcome.situation.to_string() == "do(down(1),s0)");
}

TEST_CASE("a pi variable that a test binds to anything but an action is not executed", "[book][programs][safety]") {
    const auto lamps = book("lamps");
    const std::string marker = std::string(GOLEM_TEST_WORK_DIR) + "/pi-program-marker";
    std::remove(marker.c_str());
    const std::string text = "pi(p, ?(p = ?(shell('touch " + marker + "'))) : p)";
    golem::MonitorOptions options;
    options.mode = golem::Mode::Brave;
    golem::Monitor monitor(golem::Program::parse(lamps, text), options);
    CHECK_THROWS_WITH(monitor.run(), Catch::Contains("which is not an action of the domain"));
    CHECK_FALSE(std::ifstream(marker).good());
    golem::Monitor unbound(golem::Program::parse(lamps, "pi(p, ?(true) : p)"), options);
    CHECK_THROWS_WITH(unbound.run(), Catch::Contains("before a test binds it to an action"));
}

TEST_CASE("the book-style planner's cautious run ends where offline/4 ends, under both evaluators",
          "[book][planner]") {
    const auto planner = book("small_planner");
    const auto offline = golem_test::solutions(planner, "S", "once(offline(bfs(6), s0, S, Ctx))");
    REQUIRE(!offline.empty());
    for (const char* text : {"bfs(6)", "dfs(4)"}) {
        for (const auto evaluator : {golem::Evaluator::Native, golem::Evaluator::Regression}) {
            INFO(text << " " << golem::to_string(evaluator));
            golem::Monitor monitor(golem::Program::parse(planner, text), with_evaluator(evaluator));
            const auto outcome = monitor.run();
            REQUIRE(outcome.status == golem::Status::Completed);
            const auto first = golem_test::solutions(planner, "S", std::string("once(offline(") + text + ", s0, S, Ctx))");
            REQUIRE(first.size() == 1);
            CHECK_TERM(planner, outcome.situation.to_string(), first.front());
        }
    }
    CHECK_TERM(planner, offline.front(), "do(moveToTable(e),do(move(a,b),do(move(b,c),do(moveToTable(c),s0))))");
}

TEST_CASE("the shipped planner loads, reads native situations, and is history-dependent", "[book][planner]") {
    const auto planner = golem::Domain::load(golem_test::source_path("domains/planner/planner.pl"));
    CHECK_FALSE(planner.native_problem());
    CHECK_TERMS(planner, golem_test::solutions(planner, "yes", "golem_situation_patterns:history_dependent(" +
                                                                   planner.module() + ")"),
                {"yes"});
    CHECK_TERMS(golem_test::blocks(),
                golem_test::solutions(golem_test::blocks(), "yes",
                                      "golem_situation_patterns:history_dependent(" + golem_test::blocks().module() + ")"),
                {});
}

// The witness mechanism itself (golem_lookahead): a witness is followed
// without searching only for the configuration it was found for, while
// the variables that configuration had are still unbound, and only with
// the complete lookahead.  A planted witness that names the second
// branch of a choice shows which step was taken.
TEST_CASE("a witness is reused only for its own configuration, with its variables unbound", "[book][lookahead]") {
    const auto toy = golem_test::toy();
    const std::string step = "cautious_step(put(x1) | put(x3), s0, W, _, S1, _, Ctx)";
    const std::string planted = "W = witness(put(x1) | put(x3), s0, Vars, [step(nil, do(put(x3), s0), [])])";
    CHECK_TERMS(toy, golem_test::solutions(toy, "S1", "(W = none, " + step + ")"), {"do(put(x1),s0)"});
    CHECK_TERMS(toy, golem_test::solutions(toy, "S1", "(Vars = [], " + planted + ", " + step + ")"),
                {"do(put(x3),s0)"});
    // a variable the configuration had was bound later: search afresh
    CHECK_TERMS(toy, golem_test::solutions(toy, "S1", "(Vars = [x2], " + planted + ", " + step + ")"),
                {"do(put(x1),s0)"});
    // another configuration, or another situation
    CHECK_TERMS(toy,
                golem_test::solutions(toy, "S1", "(W = witness(put(x3), s0, [], [step(nil, do(put(x3), s0), [])]), " +
                                                     step + ")"),
                {"do(put(x1),s0)"});
    CHECK_TERMS(toy,
                golem_test::solutions(toy, "S1", "(W = witness(put(x1) | put(x3), do(a, s0), [], "
                                                 "[step(nil, do(put(x3), s0), [])]), " + step + ")"),
                {"do(put(x1),s0)"});
    // the reference lookahead is the listing: it never takes a witness
    CHECK_TERMS(toy, golem_test::solutions(toy, "S1", "(Vars = [], " + planted + ", " + step + ")", "[lookahead(reference)]"),
                {"do(put(x1),s0)"});
}
