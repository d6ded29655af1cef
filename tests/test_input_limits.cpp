// Input is bounded where it enters (issue 11, "Crashes on deep terms";
// docs/robustness.md, "Limits"): text nested deeper than 1,000 brackets,
// terms deeper than 10,000 levels, lines over 1 MiB, files that are not
// regular or over 64 MiB are refused with a located error; terms built
// at run time, however deep, are written with a bound.  Nothing of this
// may end by a signal.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

const std::string kToy = golem_test::source_path("tests/domains/toy.pl");

std::string work_path(const std::string& name) { return std::string(GOLEM_TEST_WORK_DIR) + "/" + name; }

std::string work_file(const std::string& name, const std::string& text) {
    const std::string path = work_path(name);
    std::ofstream(path) << text;
    return path;
}

std::string repeated(const std::string& part, std::size_t times) {
    std::string text;
    for (std::size_t i = 0; i < times; ++i) text += part;
    return text;
}

/// Deep programs of every shape that nests: parentheses, arguments,
/// lists written with brackets, braces, and operators alone.
struct Deep {
    const char* shape;
    std::string text;
    const char* problem;
};
std::vector<Deep> deep_programs() {
    return {{"parentheses", repeated("(", 30000) + "a" + repeated(")", 30000), "brackets nested deeper than 1000"},
            {"arguments", "?(item(" + repeated("f(", 30000) + "x" + repeated(")", 30000) + "))",
             "brackets nested deeper than 1000"},
            {"nested lists", "?(member(x, " + repeated("[x,", 40000) + "x" + repeated("]", 40000) + "))",
             "brackets nested deeper than 1000"},
            {"braces", "?(" + repeated("{", 30000) + "true" + repeated("}", 30000) + ")",
             "brackets nested deeper than 1000"},
            {"a sequence of 20,000 actions", "a" + repeated(" : a", 20000), "a term nested deeper than 10000"}};
}

}  // namespace

TEST_CASE("programs nested too deep are refused, whatever nests them", "[limits][program]") {
    const auto toy = golem_test::toy();
    for (const auto& deep : deep_programs()) {
        INFO(deep.shape);
        CHECK_THROWS_WITH(golem::Program::parse(toy, deep.text), Catch::Contains(deep.problem));
    }
}

TEST_CASE("brackets inside quotes, character codes and comments do not count as nesting", "[limits][program]") {
    const auto toy = golem_test::toy();
    // each would be 2,000 deep if its brackets counted (character codes
    // such as 0'( are tested in tests/prolog/test_input_limits.pl: a long
    // list of them makes SWI-Prolog 9.0.4's reader read freed memory)
    for (const std::string& text :
         {"?(item('" + repeated("(", 2000) + "')) | a", "?(item(\"" + repeated("[", 2000) + "\")) | a",
          "?(item(`" + repeated("{", 2000) + "`)) | a",
          "a /* " + repeated("(", 2000) + " */", "a % " + repeated("(", 2000)}) {
        INFO(text.substr(0, 40));
        CHECK_NOTHROW(golem::Program::parse(toy, text));
    }
    // nesting within the bound reads
    CHECK_NOTHROW(golem::Program::parse(toy, repeated("(", 900) + "a" + repeated(")", 900)));
    CHECK_NOTHROW(golem::Program::parse(toy, "a" + repeated(" : a", 5000)));
}

TEST_CASE("a deep exogenous line is refused with its file and line, and at the prompt it is asked again",
          "[limits][exogenous]") {
    const auto toy = golem_test::toy();
    for (const auto& deep : deep_programs()) {
        INFO(deep.shape);
        const std::string file = work_file("deep.exo", "noOp\n" + deep.text + "\n");
        try {
            golem::ScriptedExogenous::from_file(toy, file);
            FAIL("no ExogenousError");
        } catch (const golem::ExogenousError& e) {
            CHECK(e.line() == 2);
            CHECK_THAT(e.what(), Catch::Contains(deep.problem));
        }
    }
    std::istringstream in(repeated("(", 50000) + "a" + repeated(")", 50000) + "\na\n");
    std::ostringstream out;
    golem::InteractiveExogenous prompt(in, out);
    golem::Monitor monitor(golem::Program::parse(toy, "put(x1)"), golem::MonitorOptions{});
    CHECK(prompt.next(toy, monitor.situation(), 1).to_string() == "a");
    CHECK_THAT(out.str(), Catch::Contains("Refused: ") && Catch::Contains("brackets nested deeper than 1000"));
}

TEST_CASE("an action built at run time deeper than the writer's bound is written abbreviated, not a crash",
          "[limits][trace]") {
    const std::string domain = golem_test::source_path("tests/domains/limits/deep_action.pl");
    for (const char* trace : {"text", "jsonl"}) {
        INFO(trace);
        const auto r = golem_test::cli("run " + domain + " --trace " + std::string(trace), false);
        CHECK(r.status == 0);
        CHECK_THAT(r.out, Catch::Contains("carry(wrapped(wrapped(") && Catch::Contains("..."));
    }
}

TEST_CASE("a fluent atom nested deeper than the native store's bound is an error naming the fluent, not a crash",
          "[limits][native]") {
    // The readable trace's world and golem verify's worlds make the store
    // write every fluent atom; SWI-Prolog's writer recurses on the C stack.
    const std::string domain = golem_test::source_path("tests/domains/limits/deep_action.pl");
    const char* message = "the axioms of fluent carried/1 give an atom with an argument nested deeper than 10000 levels";
    const auto steps = golem_test::cli("run " + domain + " --quiet", true);
    CHECK(steps.status == 2);
    CHECK_THAT(steps.out, Catch::Contains(message));
    const auto verify = golem_test::cli("verify " + domain + " --post true", true);
    CHECK(verify.status == 2);
    CHECK_THAT(verify.out, Catch::Contains(message));
    // the paper's regression evaluator keeps no atoms: the summary is written abbreviated
    const auto regression = golem_test::cli("run " + domain + " --quiet --evaluator regression", false);
    CHECK(regression.status == 0);
    CHECK_THAT(regression.out, Catch::Contains("carried(wrapped(wrapped(") && Catch::Contains("..."));
}

TEST_CASE("input files must be regular files of a bounded size, and lines of a bounded length",
          "[limits][exogenous][cli]") {
    const std::string fifo = work_path("limits.fifo");
    ::unlink(fifo.c_str());
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const std::string long_line = work_file("long-line.exo", repeated("a", (1 << 20) + 10) + "\n");
    const std::string deep_trace = work_file("deep.jsonl", repeated("[", 100000) + repeated("]", 100000) + "\n");
    struct Case {
        std::string arguments;
        const char* message;
    };
    const Case cases[] = {
        {"run " + kToy + " --exo /dev/zero", "/dev/zero: the exogenous file is not a regular file"},
        {"run " + kToy + " --exo " + fifo, "is not a regular file"},
        {"run " + kToy + " --exo " + std::string(GOLEM_TEST_WORK_DIR), "is a directory"},
        {"run " + kToy + " --exo " + long_line, "long-line.exo:1: the line is longer than 1 MiB"},
        {"replay /dev/zero", "/dev/zero: the trace is not a regular file"},
        {"replay " + deep_trace, "deep.jsonl:1: the event nests deeper than 64 levels"},
        {"run /dev/null", "/dev/null: is not a regular file (a device, FIFO or socket)"},
        {"check " + fifo, "is not a regular file"},
        {"run " + kToy + " --program ''", "--program: the program is empty"},
        {"run " + kToy + " --program ' '", "--program: the program is empty"},
    };
    for (const auto& c : cases) {
        INFO(c.arguments.substr(0, 120));
        const auto r = golem_test::cli(c.arguments, true);
        CHECK(r.status == 2);
        CHECK_THAT(r.out, Catch::Contains(c.message));
    }
}

TEST_CASE("golem replay names the line and field of an event of the wrong JSON type", "[limits][replay]") {
    const std::string start = R"({"event":"start","domain":"toy","program":"a","domain_file":")" + kToy + "\"}";
    struct Case {
        std::string second_line;
        const char* message;
    };
    const Case cases[] = {
        {"[1, 2]", ":2: not a JSON event (an object)"},
        {R"({"n": 1})", ":2: the event has no \"event\" field"},
        {R"({"event": 7})", ":2: the event has no \"event\" field"},
        {R"({"event":"exogenous","program":5})", ":2: the exogenous event's program is not a string"},
    };
    for (const auto& c : cases) {
        INFO(c.second_line);
        const std::string trace = work_file("typed.jsonl", start + "\n" + c.second_line + "\n");
        const auto r = golem_test::cli("replay " + trace, true);
        CHECK(r.status == 2);
        CHECK_THAT(r.out, Catch::Contains("typed.jsonl" + std::string(c.message)));
        CHECK_THAT(r.out, !Catch::Contains("internal error"));
    }
    const std::string bad_start = work_file("typed.jsonl", R"({"event":"start","domain":"toy","program":5})" "\n");
    const auto r = golem_test::cli("replay " + bad_start, true);
    CHECK(r.status == 2);
    CHECK_THAT(r.out, Catch::Contains("typed.jsonl:1: the start event's program is not a string"));
}

TEST_CASE("numbers out of range for an option are refused naming the option", "[limits][cli]") {
    struct Case {
        const char* arguments;
        const char* message;
    };
    const Case cases[] = {
        {"--max-recovery 18446744073709551615", "--max-recovery: Value 18446744073709551615 not in range 0 to 100"},
        {"--recovery-nodes 9223372036854775808", "--recovery-nodes: Value 9223372036854775808 not in range"},
        {"--lookahead-inferences 0", "--lookahead-inferences: Value 0 not in range 1"},
        {"--lookahead-inferences 18446744073709551615", "--lookahead-inferences: Value 18446744073709551615 not in"},
        {"--recovery-seconds nan", "--recovery-seconds: not a finite number: nan"},
        {"--recovery-seconds inf", "--recovery-seconds"},
        {"--recovery-seconds -1", "--recovery-seconds: Value -1 not in range"},
        {"--adversary -5", "--adversary: a seed is a whole number from 0 to 18446744073709551615, not -5"},
        {"--adversary 18446744073709551616", "--adversary: a seed is a whole number"},
        {"--adversary 1e3", "--adversary: a seed is a whole number"},
        {"--adversary 3 --adversary-length 9223372036854775808", "--adversary-length: Value 9223372036854775808 not"},
    };
    for (const auto& c : cases) {
        INFO(c.arguments);
        const auto r = golem_test::cli("run " + kToy + " " + c.arguments, true);
        CHECK(r.status == 2);
        CHECK_THAT(r.out, Catch::Contains(c.message));
        CHECK_THAT(r.out, !Catch::Contains("Type error") && !Catch::Contains("Program state"));
    }
    // the library refuses the same, naming the field
    const auto toy = golem_test::toy();
    golem::MonitorOptions options;
    options.recovery_seconds = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(golem::Monitor(golem::Program::parse(toy, "a"), options), Catch::Contains("recovery_seconds"));
    options = {};
    options.recovery_nodes = std::numeric_limits<std::size_t>::max();
    CHECK_THROWS_WITH(golem::Monitor(golem::Program::parse(toy, "a"), options), Catch::Contains("recovery_nodes"));
    CHECK_THROWS_AS(golem::RandomAdversary(1, 0.5, 1u << 31), golem::UsageError);
}
