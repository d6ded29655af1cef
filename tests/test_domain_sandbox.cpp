// Domain files cannot run code (issue 11; docs/robustness.md, "Threat
// model"): each file under tests/domains/unsafe/ would create the marker
// file /tmp/golem-fuzz-marker if any of it ran; each is refused with its
// file, line and reason, and the marker never appears.  --trusted-domain
// is the explicit way out.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

constexpr const char* kMarker = "/tmp/golem-fuzz-marker";

bool marker_exists() {
    std::ifstream in(kMarker);
    return static_cast<bool>(in);
}

struct Unsafe {
    const char* file;  // under tests/domains/unsafe/
    const char* where;  // the file (under unsafe/) and line the error names
    const char* problem;
};

const Unsafe kUnsafe[] = {
    {"query.pl", "query.pl:3", "a query (?- ...) would run code"},
    {"module_declaration.pl", "module_declaration.pl:1", "a domain file is not a module"},
    {"ensure_loaded_module.pl", "evil_part.pl:1", "a domain file is not a module"},
    {"library_walk.pl", "library_walk.pl:3", "a domain file may use only library(lists"},
    {"conditional.pl", "conditional.pl:3", "conditional compilation (:- if(...)) would run code"},
    {"initialization.pl", "initialization.pl:3", "is not allowed in a domain file"},
    {"dcg_term_expansion.pl", "dcg_term_expansion.pl:3", "calls shell/2, which a domain file may not run"},
    {"dcg_goal_expansion.pl", "dcg_goal_expansion.pl:3", "calls shell/2, which a domain file may not run"},
    {"dcg_user_hook.pl", "dcg_user_hook.pl:3", "a clause for user:term_expansion/4"},
    {"dcg_message_hook.pl", "dcg_message_hook.pl:3", "a clause for prolog:message/3"},
    {"dcg_golem_predicate.pl", "dcg_golem_predicate.pl:3", "a clause for golem_domain:check_domain/4"},
    {"body_shell.pl", "body_shell.pl:1", "primitive_action/1 calls shell/2"},
    {"body_open.pl", "body_open.pl:4", "f/1 calls open/3"},
    {"body_qualified.pl", "body_qualified.pl:4", "f/1 calls shell/1"},
    {"body_call_variable.pl", "body_call_variable.pl:4", "a goal only known at run time"},
    // the sandbox stops at a predicate without clauses: what comes after it is checked too
    {"after_multifile.pl", "after_multifile.pl:5", "f/1 calls shell/2"},
    {"after_undefined.pl", "after_undefined.pl:4", "f/1 calls shell/2"},
    {"include_self.pl", "include_self.pl:3", "includes itself (a cycle)"},
    {"cycle_a.pl", "cycle_b.pl:1", "includes itself (a cycle)"},
    {"include_missing.pl", "include_missing.pl:3", "include(missing_part): no such file"},
    {"include_device.pl", "include_device.pl:3", "/dev/zero is not a regular file"},
};

}  // namespace

TEST_CASE("a domain file that would run code is refused at its line, and nothing runs", "[sandbox][domain]") {
    std::remove(kMarker);
    for (const auto& unsafe : kUnsafe) {
        INFO(unsafe.file);
        const std::string path = golem_test::source_path(std::string("tests/domains/unsafe/") + unsafe.file);
        try {
            golem::Domain::load(path);
            FAIL("loaded");
        } catch (const golem::LoadError& e) {
            const std::string where = e.file() + ":" + std::to_string(e.line());
            CHECK_THAT(where, Catch::EndsWith(std::string("unsafe/") + unsafe.where));
            CHECK_THAT(e.problem(), Catch::Contains(unsafe.problem));
        }
        CHECK(!marker_exists());
        const auto check = golem_test::cli("check " + path, true);
        CHECK(check.status == 2);
        CHECK_THAT(check.out, Catch::Contains(unsafe.problem));
        CHECK(!marker_exists());
    }
}

TEST_CASE("the shipped and test domains keep to the contract the sandbox checks", "[sandbox][domain]") {
    for (const char* file :
         {"domains/blocks/blocks.pl", "domains/planner/planner.pl", "examples/04_your_domain/coffee.pl",
          "tests/domains/toy.pl", "tests/domains/book/history.pl", "tests/domains/book/lamps.pl",
          "tests/domains/book/small_planner.pl", "tests/domains/book/styles.pl"}) {
        INFO(file);
        CHECK_NOTHROW(golem::Domain::load(golem_test::source_path(file)));
    }
}

TEST_CASE("a trusted domain loads as Prolog loads it, and only when asked", "[sandbox][domain][cli]") {
    const std::string path = std::string(GOLEM_TEST_WORK_DIR) + "/trusted.pl";
    std::ofstream(path) << ":- use_module(library(readutil)).\n"
                           "primitive_action(tick).\nposs(tick, _).\n"
                           "fluent(seen(_)).\nseen(Text, s0) :- read_file_to_string('"
                        << path << "', Text, []).\nseen(T, do(_, S)) :- seen(T, S).\n";
    CHECK_THROWS_WITH(golem::Domain::load(path), Catch::Contains("a domain file may use only library("));
    golem::LoadOptions trusted;
    trusted.trusted = true;
    const golem::Domain domain = golem::Domain::load(path, trusted);
    golem::Monitor monitor(golem::Program::parse(domain, "tick : ?(seen(_))"), golem::MonitorOptions{});
    CHECK(monitor.run().status == golem::Status::Completed);
    CHECK(golem_test::cli("check " + path, false).status == 2);
    CHECK(golem_test::cli("check --trusted-domain " + path, false).status == 0);
}
