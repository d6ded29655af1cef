// Fast recovery finds exactly the paper's plan (the first shortest in
// declaration order) by searching world states; budgets stop it with a
// message; undo-first undoes the disturbance (footnote 8); the complete
// lookahead answers where the paper's depth-first Do never returns.
#include <catch2/catch.hpp>

#include <algorithm>

#include <memory>
#include <sstream>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

struct Recoveries : golem::Observer {
    std::vector<std::vector<std::string>> plans;
    std::vector<bool> shortest;
    void on_recovery(const golem::Step&, const golem::ExogenousReport& r) override {
        plans.emplace_back();
        for (const auto& a : r.plan) plans.back().push_back(a.to_string());
        shortest.push_back(r.shortest);
    }
};

}  // namespace

TEST_CASE("fast and reference recovery give the paper's two plans", "[recovery]") {
    const auto blocks = golem_test::blocks();
    for (auto how : {golem::Recovery::Fast, golem::Recovery::Reference}) {
        INFO(golem::to_string(how));
        golem::MonitorOptions options;
        options.recovery = how;
        golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"), options);
        monitor.set_exogenous_source(golem_test::paper_exogenous(blocks));
        auto seen = std::make_shared<Recoveries>();
        monitor.add_observer(seen);
        CHECK(monitor.run().status == golem::Status::Completed);
        REQUIRE(seen->plans.size() == 2);
        CHECK_TERMS(blocks, seen->plans[0], {"moveToTable(r2)"});
        CHECK_TERMS(blocks, seen->plans[1], {"moveToTable(r2)", "moveToTable(r1)", "moveToTable(a1)"});
        CHECK(seen->shortest == std::vector<bool>{true, true});
    }
}

// The differential tests cannot see a fast search that fails and leaves
// the question to the listing's (recover/5 falls back to it), since the
// plans are the same: this asks the fast search itself.
TEST_CASE("fast recovery answers the paper's disturbances with its own search", "[recovery]") {
    const auto blocks = golem_test::blocks();
    // The fast search itself, for Prog after the disturbance that led from S to S1.
    const auto fast_plan = [&](const std::string& prog, const std::string& s, const std::string& s1) {
        return golem_test::solutions(blocks, "Result",
                                     "(S = " + s + ", S1 = " + s1 + ", golem_search:search_plan(" + prog +
                                         ", S1, exo(S, S1), Result, Ctx))");
    };
    const std::string before_second = "do(move(i2,o3),do(move(f,n),do(move(n,m1),s0)))";
    CHECK_TERMS(blocks,
                fast_plan("(nil : move(m2,e1) : pi(b2,?(o(b2)) : move(b2,m2) : pi(b3,?(r(b3)) : move(b3,b2)))) : "
                          "?(goal)",
                          before_second, "do(move(r2,o2),do(move(i1,o1),S))"),
                {"plan([moveToTable(r2)],true)"});
    const std::string before_third =
        "do(move(m2,e1),do(moveToTable(r2),do(move(r2,o2),do(move(i1,o1)," + before_second + "))))";
    CHECK_TERMS(blocks,
                fast_plan("(nil : move(o2,m2) : pi(b3,?(r(b3)) : move(b3,o2))) : ?(goal)", before_third,
                          "do(move(r2,r1),do(move(r1,a1),do(move(a1,o2),S)))"),
                {"plan([moveToTable(r2),moveToTable(r1),moveToTable(a1)],true)"});
}

// After a fast recovery, the cautious interpreter's steps follow the
// witness the search's check of the plan's world left (lookahead.pl,
// plan_witness/6) instead of searching again: each of its steps must be
// the listing's.  The paper's third disturbance: three plan steps, then
// the four of the rest of the program.
TEST_CASE("after a fast recovery each step of the witness its search left is the listing's step", "[recovery][lookahead]") {
    const auto blocks = golem_test::blocks();
    const std::string before_third =
        "do(move(m2,e1),do(moveToTable(r2),do(move(r2,o2),do(move(i1,o1),do(move(i2,o3),do(move(f,n),do(move(n,m1),"
        "s0)))))))";
    const std::string goal = "(S = " + before_third +
                             ", S1 = do(move(r2,r1),do(move(r1,a1),do(move(a1,o2),S))), "
                             "native_context(S, Ctx, NS, NCtx), native_context(S1, Ctx, NS1, _), "
                             "recover((nil : move(o2,m2) : pi(b3,?(r(b3)) : move(b3,o2))) : ?(goal), NS, NS1, "
                             "recovered(Plan, _, true), Witness, NCtx), "
                             "Witness = witness(_, From, _, _), From == NS1, "
                             "witness_follows_listing(Witness, NCtx, Steps))";
    CHECK_TERMS(blocks, golem_test::solutions(blocks, "Plan-Steps", goal),
                {"[moveToTable(r2),moveToTable(r1),moveToTable(a1)]-7"});
}

TEST_CASE("a node budget stops the recovery search with a message naming it", "[recovery][budget]") {
    const auto blocks = golem_test::blocks();
    golem::MonitorOptions options;
    options.recovery_nodes = 5;
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"), options);
    monitor.set_exogenous_source(golem_test::paper_exogenous(blocks));
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::BudgetExhausted);
    CHECK(outcome.message.find("node budget of 5 situations tested") != std::string::npos);
}

TEST_CASE("a time budget stops the recovery search with a message naming it", "[recovery][budget]") {
    const auto blocks = golem_test::blocks();
    golem::MonitorOptions options;
    options.recovery_seconds = 1e-9;
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"), options);
    monitor.set_exogenous_source(golem_test::paper_exogenous(blocks));
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::BudgetExhausted);
    CHECK(outcome.message.find("time budget") != std::string::npos);
}

TEST_CASE("undo-first undoes the disturbance when the domain says how, not necessarily shortest", "[recovery][undo]") {
    const auto blocks = golem_test::blocks();
    golem::MonitorOptions options;
    options.recovery = golem::Recovery::UndoFirst;
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"), options);
    monitor.set_exogenous_source(golem_test::paper_exogenous(blocks));
    auto seen = std::make_shared<Recoveries>();
    monitor.add_observer(seen);
    CHECK(monitor.run().status == golem::Status::Completed);
    REQUIRE_FALSE(seen->plans.empty());
    // the second disturbance, move(i1,o1) : move(r2,o2), undone last move first
    CHECK_TERMS(blocks, seen->plans[0], {"moveToTable(r2)", "moveToTable(i1)"});
    CHECK_FALSE(seen->shortest[0]);
}

TEST_CASE("without undo/3 undo-first searches as fast does", "[recovery][undo]") {
    const auto toy = golem_test::toy();
    golem::MonitorOptions fast, undo;
    undo.recovery = golem::Recovery::UndoFirst;
    const auto program = golem::Program::parse(toy, "put(x1) : put(x2) : ?(has(x1) & has(x2))");
    auto drops = [&] {
        return std::make_shared<golem::ScriptedExogenous>(
            std::vector<golem::Program>{golem::Program::parse_exogenous(toy, "noOp"),
                                        golem::Program::parse_exogenous(toy, "drop(x1)")});
    };
    const std::string with_fast = golem_test::trace_without_start(program, fast, drops());
    CHECK(with_fast == golem_test::trace_without_start(program, undo, drops()));
    CHECK(with_fast.find("\"plan\":[\"put(x1)\"]") != std::string::npos);
}

TEST_CASE("the complete lookahead answers where depth-first search never returns", "[lookahead]") {
    const auto toy = golem_test::toy();
    // star(a) first tries another a, forever; count(2) needs exactly two
    const golem::Program program = golem::Program::parse(toy, "star(a) : ?(count(2))");
    golem::MonitorOptions quick;
    quick.lookahead_inferences = 100000;  // give up on depth-first search early
    golem::Monitor monitor(program, quick);
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::Completed);
    CHECK(golem_test::texts(outcome.situation.actions()) == std::vector<std::string>{"a", "a"});
    // and it is still the listing's answer where the listing answers
    golem::MonitorOptions reference;
    reference.lookahead = golem::Lookahead::Reference;
    const auto finite = golem::Program::parse(toy, "(a | put(x1)) : (b | put(x2)) : ?(has(x2))");
    CHECK(golem_test::trace_without_start(finite, reference, std::make_shared<golem::NoExogenous>()) ==
          golem_test::trace_without_start(finite, golem::MonitorOptions{}, std::make_shared<golem::NoExogenous>()));
}

TEST_CASE("a lookahead with no end is stopped by its budget with a message naming it", "[lookahead][budget]") {
    const auto toy = golem_test::toy();
    golem::MonitorOptions options;
    options.lookahead_inferences = 100000;
    options.recovery_nodes = 2000;
    // the counter grows without end: neither search can finish
    golem::Monitor monitor(golem::Program::parse(toy, "while(true, a)"), options);
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::BudgetExhausted);
    CHECK_THAT(outcome.message, Catch::Contains("node budget of 2000 configurations"));
}

// Configurations are keyed by their program up to variable renaming: a
// pi variable left free is the same configuration whichever fresh
// variable stands for it, so both programs are found stuck (the world
// cycles and every configuration is met again) within a tiny budget.
TEST_CASE("the complete lookahead recognises a configuration again when its free variables are renamed",
          "[lookahead][budget]") {
    const auto toy = golem_test::toy();
    golem::MonitorOptions options;
    options.lookahead_inferences = 2000;
    options.recovery_nodes = 10;
    for (const char* text : {"star(a : b) : ?(item(x1)) : ?(false)", "pi(x, star(a : b) : ?(item(x))) : ?(false)"}) {
        INFO(text);
        golem::Monitor monitor(golem::Program::parse(toy, text), options);
        CHECK(monitor.run().status == golem::Status::Stuck);
    }
}

// The listing yields each cautious step once for every terminating
// execution of its rest (offline/4 is not cut there): the paper's blocks
// program has one cautious step at s0, which the listing yields 12 times.
// The complete lookahead yields each step once; as relations they agree.
TEST_CASE("transEM enumerates every cautious step the paper allows, in the listing's order, under either lookahead",
          "[lookahead][monitor]") {
    const auto distinct = [](std::vector<std::string> v) {
        std::vector<std::string> out;
        for (auto& x : v)
            if (std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
        return out;
    };
    const auto steps = [&](const golem::Domain& d, const std::string& program, const char* lookahead) {
        return golem_test::solutions(d, "P1-S1", "transEM(" + program + ", s0, P1, S1, Ctx)",
                                     std::string("[lookahead(") + lookahead + ")]");
    };
    const auto blocks = golem_test::blocks();
    const auto listing = steps(blocks, "tower : ?(goal)", "reference");
    CHECK(listing.size() == 12);
    CHECK(distinct(listing).size() == 1);
    CHECK(steps(blocks, "tower : ?(goal)", "complete") == distinct(listing));
    // several cautious steps, and one branch whose rest cannot terminate
    const auto toy = golem_test::toy();
    for (const char* program : {"(put(x1) | put(x3) | a | put(x2)) : ?(has(x2) v has(x3))",
                                "pi(x, ?(item(x)) : put(x)) : ?(neg(has(x1)))"}) {
        INFO(program);
        const auto complete = steps(toy, program, "complete");
        CHECK(complete.size() >= 2);
        CHECK(complete == distinct(steps(toy, program, "reference")));
    }
}
