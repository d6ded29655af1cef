// golem report: a recorded run as one HTML page (docs/design.md, "The run
// report"), and the domain's drawing/1 declaration it draws by.  What the
// page shows in a browser is tests/report_test.py's; here: what the page
// holds, and the traces and drawings that are refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <string>

#include "support/prolog_test.hpp"

namespace {

std::string work_file(const std::string& name) { return std::string(GOLEM_TEST_WORK_DIR) + "/" + name; }

std::string paper_trace(const std::string& name, const std::string& options) {
    const std::string trace = work_file(name);
    const auto r = golem_test::cli("run " + golem_test::source_path("domains/blocks/blocks.pl") + " --exo " +
                                       golem_test::source_path("domains/blocks/paper-5.2.exo") +
                                       " --trace jsonl --trace-file " + trace + " " + options,
                                   true);
    REQUIRE(r.status == 0);
    return trace;
}

}  // namespace

TEST_CASE("the report of the paper's run is one page that holds the run and loads nothing", "[report]") {
    const std::string trace = paper_trace("report-paper.jsonl", "--world");
    const auto r = golem_test::cli("report " + trace + " -o " + work_file("report-paper.html"), false);
    CHECK(r.status == 0);
    CHECK(r.out == "wrote " + work_file("report-paper.html") + ": 12 steps, 3 disturbances, 2 recoveries\n");
    const std::string page = golem_test::file_text(work_file("report-paper.html"));
    CHECK_THAT(page, Catch::StartsWith("<!DOCTYPE html>"));
    CHECK_THAT(page, Catch::Contains("\"drawings\":[\"towers(on,ontable)\"]"));
    CHECK_THAT(page, Catch::Contains("\"plan\":[\"moveToTable(r2)\",\"moveToTable(r1)\",\"moveToTable(a1)\"]"));
    CHECK_THAT(page, !Catch::Contains("/*GOLEM_RUN*/"));
    CHECK_THAT(page, !Catch::Contains("src=\"http"));
    CHECK_THAT(page, !Catch::Contains("href=\"http"));
    // without -o, the page is written beside the trace
    CHECK(golem_test::cli("report " + trace, false).status == 0);
    CHECK(golem_test::file_text(work_file("report-paper.html")) == page);
}

TEST_CASE("a trace without world states is refused, saying how to record one", "[report][bad-input]") {
    const std::string trace = paper_trace("report-no-world.jsonl", "");
    const auto r = golem_test::cli("report " + trace + " -o " + work_file("report-no-world.html"), true);
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains(trace + ":1: the trace has no world states to draw: record it with golem run "
                                              "--trace jsonl --world"));
}

TEST_CASE("a trace whose recorded changes do not add up to its world at the end is refused", "[report][bad-input]") {
    std::string text = golem_test::file_text(paper_trace("report-edited.jsonl", "--world"));
    const std::string change = "\"added\":[\"on(m2,e1)\"]";
    REQUIRE(text.find(change) != std::string::npos);
    text.replace(text.find(change), change.size(), "\"added\":[]");
    std::ofstream(work_file("report-edited2.jsonl")) << text;
    const auto r = golem_test::cli("report " + work_file("report-edited2.jsonl") + " -o " + work_file("x.html"), true);
    CHECK(r.status == 2);
    const auto end_line = std::to_string(std::count(text.begin(), text.end(), '\n'));  // the end event is the last
    CHECK_THAT(r.out, Catch::Contains("report-edited2.jsonl:" + end_line +
                                      ": the world at the end is not the start's with the recorded changes"));
}

TEST_CASE("an atom that reads </script> cannot end the page's data", "[report][bad-input]") {
    std::ofstream(work_file("report-script.jsonl"))
        << "{\"event\":\"start\",\"domain\":\"d.pl\",\"mode\":\"brave\",\"program\":\"a\",\"world\":[\"'</script><b>x'\"]}\n"
        << "{\"event\":\"end\",\"status\":\"completed\",\"steps\":0,\"message\":\"\",\"world\":[\"'</script><b>x'\"]}\n";
    REQUIRE(golem_test::cli("report " + work_file("report-script.jsonl") + " -o " + work_file("script.html"), false)
                .status == 0);
    const std::string page = golem_test::file_text(work_file("script.html"));
    CHECK_THAT(page, !Catch::Contains("</script><b>"));
    CHECK_THAT(page, Catch::Contains("'\\u003c/script>\\u003cb>x'"));
}

TEST_CASE("a trace file that is not a trace is an error naming the line", "[report][bad-input]") {
    std::ofstream(work_file("report-bad.jsonl")) << "{\"event\":\"start\",\"world\":[]}\n[1,2]\n{}\n";
    const auto r = golem_test::cli("report " + work_file("report-bad.jsonl") + " -o " + work_file("bad.html"), true);
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains("report-bad.jsonl:2: not a JSON event (an object)"));
}

TEST_CASE("a domain's drawings go into the start event of a trace with world states", "[report][drawing]") {
    const auto coffee = golem_test::cli("run " + golem_test::source_path("domains/coffee_robot/coffee_robot.pl") +
                                            " --exo " + golem_test::source_path("domains/coffee_robot/coffee_robot.exo") +
                                            " --max-steps 4 --trace jsonl --world",
                                        false);
    CHECK(coffee.status == 1);  // stopped after 4 steps
    CHECK_THAT(coffee.out, Catch::Contains("\"drawings\":[\"places(at)\"]"));
    const auto blocks = golem_test::cli("run " + golem_test::source_path("domains/blocks/blocks.pl") +
                                            " --program 'move(a1,r1)' --trace jsonl",
                                        false);
    CHECK(blocks.status == 0);
    CHECK_THAT(blocks.out, Catch::Contains("\"event\":\"end\""));
    CHECK_THAT(blocks.out, !Catch::Contains("drawings"));  // without --world, the trace is as it was
}

TEST_CASE("a drawing that is not one, or draws undeclared fluents, is a load error naming the line",
          "[report][drawing][bad-input]") {
    const std::string head =
        "primitive_action(go(P)) :- place(P).\nplace(a).\nplace(b).\nposs(go(_), _).\nfluent(at(_)).\n"
        "at(P, do(A, S)) :- A = go(P) ; at(P, S), A \\= go(_).\nat(a, s0).\n";
    const struct {
        const char* drawing;
        const char* message;
    } cases[] = {
        {"drawing(pictures(at)).", ":8: pictures(at) is not a drawing: towers(On, Base) or places(At)"},
        {"drawing(towers(on, ontable)).", ":8: drawing towers(on,ontable): [on/2,ontable/1] must be declared primitive"},
        {"drawing(places(where)).", ":8: drawing places(where):"},
        {"drawing(places(at)) :- place(a).", ":8: drawing/1 is declared by facts, not rules"},
    };
    for (const auto& c : cases) {
        INFO(c.drawing);
        const std::string file = work_file("drawing-domain.pl");
        std::ofstream(file) << head << c.drawing << "\n";
        const auto r = golem_test::cli("check " + file, true);
        CHECK(r.status == 2);
        CHECK_THAT(r.out, Catch::Contains(file + c.message));
    }
    std::ofstream(work_file("drawing-domain.pl")) << head << "drawing(places(at)).\n";
    CHECK(golem_test::cli("check " + work_file("drawing-domain.pl"), true).status == 0);
}
