#include "support/prolog_test.hpp"

#include <SWI-Prolog.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <sstream>

#include "golem/runtime.hpp"
#include "golem/trace.hpp"

namespace golem_test {

namespace {

std::string text(term_t t) {
    char* s = nullptr;
    size_t len = 0;
    if (!PL_get_nchars(t, &len, &s, CVT_ATOM | CVT_STRING | BUF_STACK | REP_UTF8)) return {};
    return std::string(s, len);
}

void put_text(term_t t, const std::string& s) {
    if (!PL_put_chars(t, PL_STRING | REP_UTF8, s.size(), s.data())) throw std::runtime_error("put_text");
}

void put_atom(term_t t, const std::string& s) {
    if (!PL_put_chars(t, PL_ATOM | REP_UTF8, s.size(), s.data())) throw std::runtime_error("put_atom");
}

/// Discards everything a test query made when it goes out of scope.
struct Frame {
    fid_t fid = PL_open_foreign_frame();
    Frame() = default;
    Frame(const Frame&) = delete;
    Frame& operator=(const Frame&) = delete;
    ~Frame() { PL_discard_foreign_frame(fid); }
};

/// Runs Module:Name(args) once; throws with Prolog's message on error.
bool call(const char* name, int arity, term_t args) {
    predicate_t pred = PL_predicate(name, arity, "golem_testing");
    qid_t q = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG, pred, args);
    const int ok = PL_next_solution(q);
    std::string error;
    if (!ok) {
        if (term_t ex = PL_exception(q)) {
            char* s = nullptr;
            error = PL_get_chars(ex, &s, CVT_WRITEQ | BUF_STACK) ? s : "unprintable Prolog exception";
        }
    }
    PL_cut_query(q);
    if (!error.empty()) throw std::runtime_error("Prolog error in test query: " + error);
    return ok != 0;
}

void load_helpers() {
    static const bool loaded = [] {
        golem::Runtime::instance();
        Frame frame;
        term_t a = PL_new_term_refs(1);
        put_atom(a, source_path("tests/support/testing.pl"));
        predicate_t use_module = PL_predicate("use_module", 1, "user");
        qid_t q = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG, use_module, a);
        const int ok = PL_next_solution(q);
        PL_close_query(q);
        if (!ok) throw std::runtime_error("cannot load tests/support/testing.pl");
        return true;
    }();
    (void)loaded;
}

}  // namespace

std::string source_path(const std::string& relative) { return std::string(GOLEM_SOURCE_DIR) + "/" + relative; }

golem::Domain blocks() { return golem::Domain::load(source_path("domains/blocks/blocks.pl")); }
golem::Domain toy() { return golem::Domain::load(source_path("tests/domains/toy.pl")); }

std::vector<std::string> solutions(const golem::Domain& domain, const std::string& templ, const std::string& goal,
                                   const std::string& options) {
    load_helpers();
    golem::Runtime::instance();
    Frame frame;
    term_t a = PL_new_term_refs(5);
    put_atom(a, domain.module());
    put_text(a + 1, templ + ", " + goal);
    put_text(a + 2, options);
    std::vector<std::string> result;
    if (call("test_solutions", 5, a)) {
        term_t tail = PL_copy_term_ref(a + 4);
        term_t head = PL_new_term_ref();
        while (PL_get_list(tail, head, tail)) result.push_back(text(head));
    }
    return result;
}

bool same_term(const golem::Domain& domain, const std::string& actual, const std::string& expected) {
    load_helpers();
    golem::Runtime::instance();
    Frame frame;
    term_t a = PL_new_term_refs(3);
    put_atom(a, domain.module());
    put_text(a + 1, actual);
    put_text(a + 2, expected);
    return call("test_variant", 3, a);
}

bool evaluators_agree(const golem::Domain& domain, int first_seed, int count, int max_length, std::string& report) {
    load_helpers();
    golem::Runtime::instance();
    Frame frame;
    term_t a = PL_new_term_refs(6);
    put_atom(a, domain.module());
    if (!PL_put_integer(a + 1, first_seed) || !PL_put_integer(a + 2, count) || !PL_put_integer(a + 3, max_length))
        throw std::runtime_error("evaluators_agree: cannot pass integers");
    if (!call("test_differential", 6, a)) throw std::runtime_error("test_differential failed");
    report = text(a + 5);
    return text(a + 4) == "true";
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
