// Test support: paths into the source tree, and Prolog queries on the
// semantics with results compared as terms.
#pragma once

#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <memory>

#include "golem/domain.hpp"
#include "golem/error.hpp"
#include "golem/exogenous.hpp"
#include "golem/monitor.hpp"

namespace golem_test {

/// A path under the source tree (e.g. "domains/blocks/blocks.pl").
std::string source_path(const std::string& relative);

/// Terms as writeq writes them (actions, plans).
std::vector<std::string> texts(const std::vector<golem::Term>& terms);

/// The blocks world of the paper and the toy domain of the tests.
golem::Domain blocks();
golem::Domain toy();

/// The instances of `templ` for every solution of `goal`, in order, as
/// writeq writes them.  `goal` may use the variable Ctx, bound to a
/// context for `domain` with the given options (a Prolog list).
std::vector<std::string> solutions(const golem::Domain& domain, const std::string& templ, const std::string& goal,
                                   const std::string& options = "[]");

/// Whether `actual` and `expected` are texts of the same term (up to
/// variable names), read with the domain's operators.
bool same_term(const golem::Domain& domain, const std::string& actual, const std::string& expected);

/// Whether two lists of term texts are element by element the same terms.
bool same_terms(const golem::Domain& domain, const std::vector<std::string>& actual,
                const std::vector<std::string>& expected);

/// Compares the native and the regression evaluators on `count` seeded
/// random histories (tests/support/differential.pl); true when they
/// agree, with `report` saying what was compared or the first difference.
/// `order` atoms_first asks each history's last situation its ground
/// atoms first (differential.pl says why).
bool evaluators_agree(const golem::Domain& domain, int first_seed, int count, int max_length, std::string& report,
                      const std::string& order = "lists_first");

/// The LoadError loading a file of the source tree throws (a test failure
/// when it throws none).
golem::LoadError load_error(const std::string& relative);

/// The JSONL trace of a monitored run, without its start event (which
/// names the options).
std::string trace_without_start(const golem::Program& program, const golem::MonitorOptions& options,
                                std::shared_ptr<golem::ExogenousSource> source);

/// Runs a shell command, returning its stdout and exit status.
struct CommandResult {
    int status = -1;
    std::string out;
};
CommandResult run_command(const std::string& command);

/// Runs the golem command line tool with `arguments` (a shell word list);
/// its stderr joins the output when `with_stderr`, else it is dropped.
CommandResult cli(const std::string& arguments, bool with_stderr);

/// While alive, this thread's Prolog stack limit is `bytes`.
class StackLimit {
public:
    explicit StackLimit(long long bytes);
    ~StackLimit();
    StackLimit(const StackLimit&) = delete;
    StackLimit& operator=(const StackLimit&) = delete;

private:
    long long previous_ = 0;
};

/// The whole text of a file (empty when it cannot be read).
std::string file_text(const std::string& path);

/// The paper's Section 5.2 disturbances (domains/blocks/paper-5.2.exo),
/// one after each step.
std::shared_ptr<golem::ScriptedExogenous> paper_exogenous(const golem::Domain& blocks);

}  // namespace golem_test

namespace golem_test {
/// The texts, one per line, for failure messages.
std::string joined(const std::vector<std::string>& texts);
}  // namespace golem_test

/// Checks that a list of term texts is, in order, the expected terms.
#define CHECK_TERMS(domain, actual, ...)                                   \
    do {                                                                   \
        const std::vector<std::string> actual_terms_ = (actual);           \
        const std::vector<std::string> expected_terms_ = __VA_ARGS__;      \
        INFO("actual:\n" << golem_test::joined(actual_terms_));            \
        CHECK(golem_test::same_terms(domain, actual_terms_, expected_terms_)); \
    } while (0)

/// Checks that one term text is the expected term.
#define CHECK_TERM(domain, actual, expected)                               \
    do {                                                                   \
        const std::string actual_term_ = (actual);                         \
        INFO("actual: " << actual_term_);                                  \
        CHECK(golem_test::same_term(domain, actual_term_, expected));      \
    } while (0)
