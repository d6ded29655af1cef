// Reading and checking programs: the paper's syntax, located syntax
// errors, unknown actions and procedures, wrong arities, and conditions
// that are not the domain's; printing in the paper's layout.
#include <catch2/catch.hpp>
#include <malloc.h>

#include <cstddef>

#include "golem/error.hpp"
#include "golem/program.hpp"
#include "support/prolog_test.hpp"

namespace {
std::string program_error(const golem::Domain& domain, const std::string& text) {
    try {
        golem::Program::parse(domain, text);
    } catch (const golem::ProgramError& e) {
        return e.what();
    }
    FAIL("no ProgramError for " << text);
    return {};
}
}  // namespace

TEST_CASE("programs are read in the paper's syntax", "[program]") {
    const auto blocks = golem_test::blocks();
    CHECK_TERM(blocks, golem::Program::parse(blocks, "tower : ?(goal)").to_string(), "':'(tower, ?(goal))");
    CHECK_TERM(blocks, golem::Program::parse(blocks, "(makeParis | makeRome)").to_string(), "'|'(makeParis, makeRome)");
    CHECK_TERM(blocks, golem::Program::parse(blocks, "?(clear(e1) & neg(ontable(f)) v on(a1, r1)).").to_string(),
               "?(v(&(clear(e1), neg(ontable(f))), on(a1, r1)))");
    CHECK_NOTHROW(golem::Program::parse(
        blocks, "pi(b, ?(m(b)) : if(clear(b), moveToTable(b), nil) : while(neg(ontable(b)), moveToTable(b)))"));
    CHECK_NOTHROW(golem::Program::parse(blocks, "star(pi(x, pi(y, move(x, y))))"));
}

TEST_CASE("a syntax error says so and where", "[program][errors]") {
    const auto blocks = golem_test::blocks();
    const std::string message = program_error(blocks, "move(a1, ");
    CHECK(message.find("Syntax error") != std::string::npos);
    CHECK(message.find("column") != std::string::npos);
    CHECK(program_error(blocks, "tower. makeRome.").find("more than one term") != std::string::npos);
    CHECK(program_error(blocks, "").find("empty") != std::string::npos);
}

TEST_CASE("unknown actions and procedures and wrong arities are refused", "[program][errors]") {
    const auto blocks = golem_test::blocks();
    CHECK(program_error(blocks, "fly(r1)").find("unknown action or procedure: fly(r1)") != std::string::npos);
    CHECK(program_error(blocks, "tower : makeLondon").find("makeLondon") != std::string::npos);
    const std::string arity = program_error(blocks, "move(r1)");
    CHECK(arity.find("wrong number of arguments") != std::string::npos);
    CHECK(arity.find("move/2") != std::string::npos);
}

TEST_CASE("conditions may only use fluents and the domain's own predicates", "[program][errors]") {
    const auto blocks = golem_test::blocks();
    CHECK(program_error(blocks, "?(shell('rm -rf /'))").find("shell/1") != std::string::npos);
    CHECK(program_error(blocks, "?(halt)").find("halt/0") != std::string::npos);
    CHECK(program_error(blocks, "?(assertz(block(z)))").find("assertz/1") != std::string::npos);
    CHECK(program_error(blocks, "?(goal & lists:append(_, _, _))").find("another module") != std::string::npos);
    CHECK(program_error(blocks, "?(poss(move(r1, r2), s0))").find("poss/2") != std::string::npos);
    CHECK_NOTHROW(golem::Program::parse(blocks, "?(m(m1) & r1 \\= r2 & goal)"));
}

TEST_CASE("exogenous programs use exogenous actions; noOp is nothing", "[program]") {
    const auto toy = golem_test::toy();
    CHECK(golem::Program::parse_exogenous(toy, "noOp").is_no_op());
    CHECK(golem::Program::parse_exogenous(toy, "noOp.").is_no_op());
    CHECK_FALSE(golem::Program::parse_exogenous(toy, "drop(x1) : a").is_no_op());
    // put/1 is the robot's, not the world's
    CHECK_THROWS_AS(golem::Program::parse_exogenous(toy, "put(x1)"), golem::ExogenousError);
    // procedures are robot programs
    CHECK_THROWS_AS(golem::Program::parse_exogenous(toy, "either"), golem::ExogenousError);
    CHECK_THROWS_AS(golem::Program::parse(toy, "noOp"), golem::ProgramError);
}

TEST_CASE("programs print in the paper's layout", "[program]") {
    const auto blocks = golem_test::blocks();
    CHECK(golem::Program::parse(blocks, "(nil : move(m2,e1)) : ?(goal)").paper_text() ==
          "(nil : move(m2,e1)) : ?(goal)");
    CHECK(golem::Program::parse(blocks, "(moveToTable(r2) : moveToTable(r1)) : nil").paper_text() ==
          "(moveToTable(r2) : moveToTable(r1)) : nil");
    CHECK(golem::Program::parse(blocks, "tower : (makeParis | makeRome) : nil").paper_text() ==
          "tower : (makeParis | makeRome) : nil");
    CHECK(golem::Program::parse(blocks, "pi(b1, ?(m(b1)) : move(b1,e1))").paper_text() ==
          "pi(b1,?(m(b1)) : move(b1,e1))");
}

// The text golem fetches from Prolog (printed programs, error messages)
// lives in SWI-Prolog's string buffers, which Prolog frees only when a
// foreign predicate returns; golem's calls from C++ must free them
// themselves, or a long-running monitor grows with every program read.
TEST_CASE("reading and printing programs does not accumulate memory", "[program][memory]") {
    const auto blocks = golem_test::blocks();
    const auto read_and_print = [&](int times) {
        for (int i = 0; i < times; ++i) {
            const golem::Program p = golem::Program::parse(blocks, "pi(b, ?(r(b)) : moveToTable(b)) : move(r1, r2)");
            CHECK(!p.paper_text().empty());
            CHECK(!p.to_string().empty());
            CHECK_THROWS_AS(golem::Program::parse(blocks, "move(r1,"), golem::ProgramError);
        }
    };
    read_and_print(1000);  // warm-up: caches, first-use tables
    const std::size_t before = mallinfo2().uordblks;
    if (before == 0) {
        WARN("mallinfo2() reports nothing under this build's allocator (a sanitizer?): not measured");
        return;
    }
    read_and_print(10000);
    const std::size_t after = mallinfo2().uordblks;
    INFO("heap in use: " << before << " -> " << after << " bytes");
    // Without the buffers freed this grows by about 2 KB a round (20 MB).
    CHECK(after < before + 2 * 1024 * 1024);
}
