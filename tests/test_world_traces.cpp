// The readable steps trace (--trace steps, --quiet) and world states in
// the JSONL trace (--world), on the paper's Section 5.2 run.  The
// expected changes are the blocks world's successor-state axioms worked
// by hand: moveToTable(r2) with r2 on o2 makes ontable(r2) and clear(o2)
// true and on(r2,o2) false.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>

#include "support/prolog_test.hpp"

namespace {

std::string paper_run(const std::string& options) {
    const auto result = golem_test::cli("run " + golem_test::source_path("domains/blocks/blocks.pl") + " --exo " +
                                            golem_test::source_path("domains/blocks/paper-5.2.exo") + " " + options,
                                        false);
    REQUIRE(result.status == 0);
    return result.out;
}

}  // namespace

TEST_CASE("the steps trace numbers the steps, says who acted and what changed", "[trace][world]") {
    const std::string out = paper_run("--trace steps");
    CHECK_THAT(out, Catch::StartsWith("program: tower : ?(goal) (cautious)\nworld at the start: ontable(r1) "));
    CHECK_THAT(out, Catch::Contains("step 1 (robot): test\n  world: move(n,m1), move(f,n), move(i2,o3)\n"));
    CHECK_THAT(out, Catch::Contains("  relevant: recovery moveToTable(r2)\n"
                                    "step 3 (recovery): moveToTable(r2)\n"
                                    "    + ontable(r2) clear(o2)\n"
                                    "    - on(r2,o2)\n"
                                    "step 4 (robot): move(m2,e1)\n"
                                    "    + on(m2,e1)\n"
                                    "    - ontable(m2) clear(e1)\n"));
    CHECK_THAT(out, Catch::Contains("step 6 (recovery): moveToTable(r2)\n"));
    CHECK_THAT(out, Catch::Contains("step 8 (recovery): moveToTable(a1)\n"));
    CHECK_THAT(out, Catch::Contains("step 9 (robot): move(o2,m2)\n"));
    CHECK_THAT(out, Catch::Contains("completed after 12 steps\n3 disturbances, 2 recoveries: moveToTable(r2); "
                                    "moveToTable(r2) : moveToTable(r1) : moveToTable(a1)\n"));
    // rome, built as e1, m2, o2, r1
    CHECK_THAT(out, Catch::Contains("world at the end: on(r1,o2) on(o2,m2) on(m2,e1) "));
    CHECK(out.find(">Enter") == std::string::npos);  // no prompt where nothing is asked
}

TEST_CASE("a quiet run prints the summary alone (--quiet)", "[trace][world]") {
    const std::string out = paper_run("--quiet");
    CHECK_THAT(out, Catch::StartsWith("completed after 12 steps\n3 disturbances, 2 recoveries"));
    CHECK(std::count(out.begin(), out.end(), '\n') == 4);
    // the last line, by the domain's drawing/1: "rome" stands as the paper's run leaves it, with the
    // first disturbance's piles (move(n,m1), move(f,n), move(i2,o3)) and i1 on o1 from the second
    CHECK_THAT(out, Catch::EndsWith("\ntowers, bottom first: a1; r2; o1 i1; o3 i2; m1 n f; e1 m2 o2 r1; s1\n"));
}

TEST_CASE("a domain drawn as places says what is where at the end", "[trace][world][drawing]") {
    const auto r = golem_test::cli("run " + golem_test::source_path("domains/coffee_robot/coffee_robot.pl") +
                                       " --exo " + golem_test::source_path("domains/coffee_robot/coffee_robot.exo") +
                                       " --max-steps 3 --quiet",
                                   false);
    CHECK(r.status == 1);
    CHECK_THAT(r.out, Catch::EndsWith("\nat: kitchen\n"));  // gone for the coffee that o2 asked for
}

TEST_CASE("the JSONL trace with --world: the changes add up to the world at the end", "[trace][world][cli]") {
    const std::string out = paper_run("--trace jsonl --world");
    std::istringstream lines(out);
    std::string line;
    std::set<std::string> world;
    std::set<std::string> end_world;
    std::size_t steps = 0;
    while (std::getline(lines, line)) {
        const auto event = nlohmann::json::parse(line);
        const std::string kind = event.at("event");
        if (kind == "start") {
            for (const auto& atom : event.at("world")) world.insert(atom.get<std::string>());
            CHECK(world.count("ontable(r1)") == 1);
            CHECK(world.count("clear(f)") == 1);
        }
        if (kind == "step" || kind == "exogenous") {
            for (const auto& atom : event.at("removed")) CHECK(world.erase(atom.get<std::string>()) == 1);
            for (const auto& atom : event.at("added")) CHECK(world.insert(atom.get<std::string>()).second);
        }
        if (kind == "step") {
            ++steps;
            const std::size_t n = event.at("n");
            const bool by_recovery = n == 3 || n == 6 || n == 7 || n == 8;
            CHECK(event.at("by") == (by_recovery ? "recovery" : "robot"));
            if (n == 3) {
                CHECK(event.at("added") == nlohmann::json::array({"ontable(r2)", "clear(o2)"}));
                CHECK(event.at("removed") == nlohmann::json::array({"on(r2,o2)"}));
            }
        }
        if (kind == "end")
            for (const auto& atom : event.at("world")) end_world.insert(atom.get<std::string>());
    }
    CHECK(steps == 12);
    CHECK(world == end_world);
    CHECK(end_world.count("on(r1,o2)") == 1);
}

TEST_CASE("a trace with --world replays, and --world needs the JSONL trace", "[trace][world][cli]") {
    const std::string file = std::string(GOLEM_TEST_WORK_DIR) + "/paper-world.jsonl";
    paper_run("--trace jsonl --world --trace-file " + file);
    const auto replayed = golem_test::cli("replay " + file, true);
    CHECK(replayed.status == 0);
    CHECK_THAT(replayed.out, Catch::Contains("all the same"));
    const auto text = golem_test::cli("run " + golem_test::source_path("domains/blocks/blocks.pl") + " --world", true);
    CHECK(text.status == 2);
    CHECK_THAT(text.out, Catch::Contains("--world is for the JSONL trace"));
}

TEST_CASE("with --world, each action of a situation is marked as the robot's, the world's or a recovery's",
          "[trace][world][cli]") {
    // The paper's final situation (its Section 5.2 trace, oldest first): the first two
    // disturbances (5 actions), recovery moveToTable(r2), the robot's move(m2,e1), the third
    // disturbance (3), the three-action recovery, and the robot's last two moves.
    const std::vector<std::string> expected = {"world",    "world",    "world",    "world", "world",
                                               "recovery", "robot",    "world",    "world", "world",
                                               "recovery", "recovery", "recovery", "robot", "robot"};
    std::istringstream lines(paper_run("--trace jsonl --world --situation-limit 2"));
    std::string line;
    while (std::getline(lines, line)) {
        const auto event = nlohmann::json::parse(line);
        if (event.at("event") == "end") {
            CHECK(event.at("situation_by").get<std::vector<std::string>>() == expected);
            CHECK(event.at("situation").size() == expected.size());
        }
        if (event.at("event") == "step" && event.at("n") == 6) {
            // the step lists the newest two actions: the third disturbance's last, and moveToTable(r2)
            CHECK(event.at("situation") == nlohmann::json::array({"move(r2,r1)", "moveToTable(r2)"}));
            CHECK(event.at("situation_by") == nlohmann::json::array({"world", "recovery"}));
        }
    }
}
