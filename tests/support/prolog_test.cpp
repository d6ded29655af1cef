#include "support/prolog_test.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <sstream>

#include "golem/trace.hpp"
#include "prolog.hpp"

namespace golem_test {

namespace {

using golem::detail::Call;
using golem::detail::Determinism;
using golem::detail::In;

void load_helpers() {
    static const bool loaded = [] {
        Call("use_module", {In::atom(source_path("tests/support/testing.pl"))}, 0, Determinism::Det, "user");
        return true;
    }();
    (void)loaded;
}

}  // namespace

std::string source_path(const std::string& relative) { return std::string(GOLEM_SOURCE_DIR) + "/" + relative; }

std::vector<std::string> texts(const std::vector<golem::Term>& terms) {
    std::vector<std::string> out;
    for (const auto& t : terms) out.push_back(t.to_string());
    return out;
}

golem::Domain blocks() { return golem::Domain::load(source_path("domains/blocks/blocks.pl")); }
golem::Domain toy() { return golem::Domain::load(source_path("tests/domains/toy.pl")); }

std::vector<std::string> solutions(const golem::Domain& domain, const std::string& templ, const std::string& goal,
                                   const std::string& options) {
    load_helpers();
    const Call found("test_solutions", {In::atom(domain.module()), In::text(templ + ", " + goal), In::text(options)}, 2,
                     Determinism::Det, "golem_testing");
    std::vector<std::string> result;
    golem::detail::for_each_element(found.out(1), [&](term_t s) { result.push_back(golem::detail::text_of(s)); });
    return result;
}

bool same_term(const golem::Domain& domain, const std::string& actual, const std::string& expected) {
    load_helpers();
    return Call("test_variant", {In::atom(domain.module()), In::text(actual), In::text(expected)}, 0,
                Determinism::Semidet, "golem_testing")
        .succeeded();
}

bool evaluators_agree(const golem::Domain& domain, int first_seed, int count, int max_length, std::string& report,
                      const std::string& order) {
    load_helpers();
    const Call compared("test_differential",
                        {In::atom(domain.module()), In::integer(first_seed), In::integer(count), In::integer(max_length),
                         In::atom(order)},
                        2, Determinism::Det, "golem_testing");
    report = golem::detail::text_of(compared.out(1));
    return golem::detail::atom_of(compared.out(0)) == "true";
}

bool same_terms(const golem::Domain& domain, const std::vector<std::string>& actual,
                const std::vector<std::string>& expected) {
    if (actual.size() != expected.size()) return false;
    for (std::size_t i = 0; i < actual.size(); ++i)
        if (!same_term(domain, actual[i], expected[i])) return false;
    return true;
}

golem::LoadError load_error(const std::string& relative) {
    try {
        golem::Domain::load(source_path(relative));
    } catch (const golem::LoadError& e) {
        return e;
    }
    FAIL("loading " << relative << " did not throw LoadError");
    throw std::logic_error("not reached");
}

std::string trace_without_start(const golem::Program& program, const golem::MonitorOptions& options,
                                std::shared_ptr<golem::ExogenousSource> source) {
    golem::Monitor monitor(program, options);
    monitor.set_exogenous_source(std::move(source));
    std::ostringstream out;
    monitor.add_observer(std::make_shared<golem::JsonlTrace>(out, "d"));
    monitor.run();
    const std::string all = out.str();
    return all.substr(all.find('\n') + 1);
}

CommandResult run_command(const std::string& command) {
    CommandResult result;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) return result;
    std::array<char, 4096> buffer{};
    size_t n = 0;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.out.append(buffer.data(), n);
    const int status = pclose(pipe);
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

}  // namespace golem_test

namespace golem_test {
StackLimit::StackLimit(long long bytes) {
    load_helpers();
    const Call limit("test_stack_limit", {In::integer(bytes)}, 1, Determinism::Det, "golem_testing");
    int64_t previous = 0;
    if (!PL_get_int64(limit.out(0), &previous)) throw std::runtime_error("test_stack_limit gave no limit");
    previous_ = previous;
}

StackLimit::~StackLimit() {
    try {
        load_helpers();
        const Call limit("test_stack_limit", {In::integer(previous_)}, 1, Determinism::Det, "golem_testing");
    } catch (...) {
    }
}

std::string file_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string joined(const std::vector<std::string>& texts) {
    std::string out;
    for (const auto& t : texts) out += "  " + t + "\n";
    return out;
}
CommandResult cli(const std::string& arguments, bool with_stderr) {
    return run_command(std::string(GOLEM_CLI) + " " + arguments + (with_stderr ? " 2>&1" : " 2>/dev/null"));
}

std::shared_ptr<golem::ScriptedExogenous> paper_exogenous(const golem::Domain& blocks) {
    return std::make_shared<golem::ScriptedExogenous>(
        golem::ScriptedExogenous::from_file(blocks, source_path("domains/blocks/paper-5.2.exo")));
}

}  // namespace golem_test
