// golem check finds the mistakes people make (issue 16): a fluent without
// its declaration, actions the domain does not declare, exogenous lines
// with variables, other notations for sequence and negation; and on
// success it says in one line what the domain declares.  The domain is
// tests/domains/mail/mail_delivery.pl, written in Knowledge in Action's
// style.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>

#include "support/prolog_test.hpp"

namespace {

const std::string kMail = golem_test::source_path("tests/domains/mail/mail_delivery.pl");
const std::string kMailExo = golem_test::source_path("tests/domains/mail/mail_delivery.exo");

std::string work_file(const std::string& name) { return std::string(GOLEM_TEST_WORK_DIR) + "/" + name; }

/// The mail domain with its fluent/1 declaration of door_open left out.
std::string mail_without_door_declaration() {
    std::string domain = golem_test::file_text(kMail);
    const std::string declaration = "fluent(door_open(_)).\n";
    REQUIRE(domain.find(declaration) != std::string::npos);
    domain.erase(domain.find(declaration), declaration.size());
    const std::string file = work_file("mail_undeclared_fluent.pl");
    std::ofstream(file) << domain;
    return file;
}

/// Every event of a run but the start (which names the evaluator).
std::string events(const std::string& domain, const std::string& evaluator) {
    const auto r = golem_test::cli("run " + domain + " --exo " + kMailExo + " --trace jsonl --evaluator " + evaluator +
                                       " 2>/dev/null",
                                   false);
    CHECK(r.status == 0);
    return r.out.substr(r.out.find('\n') + 1);
}

}  // namespace

TEST_CASE("check says in one line what a good domain declares", "[check]") {
    const auto r = golem_test::cli("check " + kMail, false);
    CHECK(r.status == 0);
    CHECK(r.out == kMail +
                       ": ok: actions go/1, pickup/1, putdown/1, open_door/1; exogenous close_door/1, drop/1; "
                       "4 fluents, 1 defined; 3 procedures; native evaluator\n");
}

TEST_CASE("a fluent with clauses but no declaration is a located warning, and both evaluators run it alike",
          "[check][evaluators]") {
    const std::string file = mail_without_door_declaration();
    const auto r = golem_test::cli("check " + file, true);
    CHECK(r.status == 0);
    // door_open(o1, s0) is the first clause of door_open/2, on line 47 of the file without the declaration
    CHECK_THAT(r.out, Catch::Contains("warning: " + file +
                                      ":47: door_open/2 has clauses for s0 and do(A, S) but is not declared a "
                                      "fluent: declare fluent(door_open(_))"));
    const std::string native = events(file, "native");
    CHECK(native == events(file, "regression"));
    // and the run is the declared domain's: the same steps, disturbances and recoveries
    CHECK(native == events(kMail, "native"));
    CHECK_THAT(native, Catch::Contains("\"plan\":[\"open_door(o3)\"]"));
}

TEST_CASE("a ground action the domain does not declare is refused, in a program and in an exogenous file",
          "[check][bad-input]") {
    const auto program = golem_test::cli("check " + kMail + " --program 'go(o9)'", true);
    CHECK(program.status == 2);
    CHECK_THAT(program.out, Catch::Contains("go(o9) is not one of the domain's primitive actions: "
                                            "primitive_action(go(o9)) does not hold (go/1 is declared"));
    std::ofstream(work_file("mail-o9.exo")) << "noOp\nclose_door(o9)\n";
    const auto exo = golem_test::cli("check " + kMail + " --exo " + work_file("mail-o9.exo"), true);
    CHECK(exo.status == 2);
    CHECK_THAT(exo.out, Catch::Contains("mail-o9.exo:2: close_door(o9) is not one of the domain's exogenous actions"));
    // an action under pi is checked for some value of its variable
    CHECK(golem_test::cli("check " + kMail + " --program 'pi(o, ?(office(o)) : go(o))'", true).status == 0);
}

TEST_CASE("an exogenous line with a variable is refused, naming the variable", "[check][bad-input]") {
    std::ofstream(work_file("mail-variable.exo")) << "close_door(Office)\n";
    const auto named = golem_test::cli("check " + kMail + " --exo " + work_file("mail-variable.exo"), true);
    CHECK(named.status == 2);
    CHECK_THAT(named.out, Catch::Contains("mail-variable.exo:1: the exogenous program has the variable Office"));
    std::ofstream(work_file("mail-anonymous.exo")) << "noOp\nclose_door(_)\n";
    const auto anonymous = golem_test::cli("check " + kMail + " --exo " + work_file("mail-anonymous.exo"), true);
    CHECK(anonymous.status == 2);
    CHECK_THAT(anonymous.out, Catch::Contains("mail-anonymous.exo:2: the exogenous program has an anonymous variable"));
}

TEST_CASE("other notations for sequence, choice and negation get a hint", "[check][bad-input]") {
    const struct {
        const char* program;
        const char* hint;
    } cases[] = {
        {"go(corridor) , go(o1)", "golem writes a sequence as P1 : P2"},
        {"go(corridor) ; go(o1)", "golem writes a sequence as P1 : P2 and a choice as P1 | P2"},
        {"?(\\+ robot_at(o1)) : go(o1)", "is not a condition: write negation as neg(C)"},
        {"?(not(robot_at(o1))) : go(o1)", "is not a condition: write negation as neg(C)"},
        {"?(robot_at(o1) ; robot_at(o2))", "write disjunction as C1 v C2"},
        {"?(robot_at(o1), robot_at(o2))", "a test has one condition: write a conjunction as ?(C1 & C2)"},
    };
    for (const auto& c : cases) {
        INFO(c.program);
        const auto r = golem_test::cli("check " + kMail + " --program '" + c.program + "'", true);
        CHECK(r.status == 2);
        CHECK_THAT(r.out, Catch::Contains(c.hint));
    }
}

TEST_CASE("a warning from SWI-Prolog names the domain's predicates without golem's module for the domain",
          "[check]") {
    const std::string file = work_file("discontiguous.pl");
    std::ofstream(file) << "primitive_action(go).\nposs(go, _).\nproc(a, go).\ndefault_program(a).\nproc(b, go).\n";
    const auto r = golem_test::cli("check " + file, true);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("warning: " + file + ":5: Clauses of proc/2 are not together in the source-file"));
    CHECK_THAT(r.out, !Catch::Contains("golem_domain_"));
}

TEST_CASE("a condition that would flounder is refused before the run", "[check][bad-input]") {
    const auto r = golem_test::cli("check " + kMail + " --program '?(some(x, neg(delivered(x))))'", true);
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains("the condition some(x,neg(delivered(x))) would flounder: neg(delivered(x)) is "
                                      "asked before anything binds its variables"));
    CHECK(golem_test::cli("check " + kMail + " --program '?(some(x, letter(x) & neg(delivered(x))))'", true).status ==
          0);
}
