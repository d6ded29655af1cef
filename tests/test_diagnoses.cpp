// Stuck says why: the first thing the program would do, and the
// precondition atom or the test that fails (prolog/golem/explanation.pl).
#include <catch2/catch.hpp>

#include <fstream>
#include <string>

#include "support/prolog_test.hpp"

namespace {

std::string stuck_run(const std::string& domain, const std::string& arguments) {
    const auto result = golem_test::cli("run " + golem_test::source_path(domain) + " " + arguments, false);
    CHECK(result.status == 1);
    return result.out;
}

}  // namespace

TEST_CASE("stuck names the test that does not hold: the paper's missing p block", "[diagnoses]") {
    // Footnote 9: the brave interpreter commits to makeParis and finds no
    // block with the letter p for its fourth block.
    CHECK_THAT(stuck_run("domains/blocks/blocks.pl", "--program 'tower : ?(goal)' --mode brave"),
               Catch::Contains("Stuck: no step of the program is possible (the brave interpreter reached a dead end): "
                               "the test ?(p(b4)) does not hold.\n"));
}

TEST_CASE("a cautious run that is stuck says where its first choices get stuck off-line", "[diagnoses]") {
    // makeParis alone: s1 is the base, then the first i, r and a blocks (i1, r1, a1, in the
    // order the domain declares them) go on it, and no block has the letter p (footnote 9)
    CHECK_THAT(stuck_run("domains/blocks/blocks.pl", "--program 'makeParis : ?(goal)'"),
               Catch::Contains("Stuck: no step of the program leads to a terminating execution (taking its first "
                               "choices off-line, after move(i1,s1):move(r1,i1):move(a1,r1): the test ?(p(b4)) does "
                               "not hold).\n"));
}

TEST_CASE("stuck names the action and the precondition that fails", "[diagnoses]") {
    CHECK_THAT(stuck_run("domains/coffee_robot/coffee_robot.pl", "--program charge"),
               Catch::Contains("Stuck: no step of the program is possible: charge is not possible: "
                               "battery_low does not hold.\n"));
    CHECK_THAT(stuck_run("domains/coffee_robot/coffee_robot.pl", "--program 'go(o2) : open_door(o2)' --mode brave"),
               Catch::Contains("open_door(o2) is not possible: door_open(o2) holds.\n"));
}

TEST_CASE("unrecoverable says what the program can no longer do, and why", "[diagnoses]") {
    // the office robot has go/1 and give_mail/1: neither unlocks a door
    const std::string out = stuck_run("examples/05_robot_loop/office.pl",
                                      "--program 'go(o3) : go(o4) : give_mail(o4)' --mode brave --exo " +
                                          golem_test::source_path("tests/data/office_both_doors_locked.exo"));
    CHECK_THAT(out, Catch::Contains("Unrecoverable: after the exogenous program lock(hall,o4):lock(o3,o4) the program "
                                    "can no longer terminate (go(o4) is not possible: locked_between(o3,o4) holds, "
                                    "and no single action of the robot changes that), "
                                    "and no recovery plan of at most 3 actions repairs it.\n"));
}

TEST_CASE("unrecoverable does not say that nothing changes a condition that an action changes", "[diagnoses]") {
    // the mail robot's open_door(o3) opens o3 (from the corridor): with no plan allowed, the run is
    // unrecoverable, but the door is not beyond the robot
    const std::string exo = std::string(GOLEM_TEST_WORK_DIR) + "/mail-close-o3.exo";
    std::ofstream(exo) << "close_door(o3)\n";
    const std::string out = stuck_run("tests/domains/mail/mail_delivery.pl",
                                      "--program 'go(corridor) : go(o3)' --mode brave --max-recovery 0 --exo " + exo);
    CHECK_THAT(out, Catch::Contains("(go(o3) is not possible: office(o3)->door_open(o3);true fails), and no recovery "
                                    "plan of at most 0 actions repairs it.\n"));
}

TEST_CASE("a refused disturbance shows a disjunctive precondition without situations", "[diagnoses]") {
    // the mail robot's drop(X), made possible also in o1 for any letter
    std::string domain = golem_test::file_text(golem_test::source_path("tests/domains/mail/mail_delivery.pl"));
    const std::string axiom = "poss(drop(X), S) :- carrying(X, S).";
    REQUIRE(domain.find(axiom) != std::string::npos);
    domain.replace(domain.find(axiom), axiom.size(), "poss(drop(X), S) :- carrying(X, S) ; robot_at(o1, S), letter(X).");
    const std::string file = std::string(GOLEM_TEST_WORK_DIR) + "/mail_disjunctive_poss.pl";
    std::ofstream(file) << domain;
    std::ofstream(std::string(GOLEM_TEST_WORK_DIR) + "/mail-drop.exo") << "drop(l2)\n";
    for (const char* evaluator : {"native", "regression"}) {
        INFO(evaluator);
        const auto r = golem_test::cli("run " + file + " --exo " + GOLEM_TEST_WORK_DIR + "/mail-drop.exo --evaluator " +
                                           evaluator,
                                       false);
        CHECK(r.status == 0);
        CHECK_THAT(r.out, Catch::Contains("Refused: drop(l2) is not possible: carrying(l2);robot_at(o1),letter(l2) "
                                          "fails; the model is left as it was.\n"));
        CHECK_THAT(r.out, !Catch::Contains("golem_sit"));
    }
}
