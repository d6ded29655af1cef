// libFuzzer target: loading a domain from text.  Each input is written to
// one file and loaded into one module (each load replaces the last), then
// the load-time analyses run on it (progression, symmetry classes).  The
// sandbox is checked too: the dictionary offers shell/1 and file writes
// of the marker file /tmp/golem-fuzz-marker, and an input after which the
// marker exists aborts (a domain file ran code).
#include <SWI-Prolog.h>
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>

#include "golem/golem.hpp"
#include "outcome_feedback.hpp"

namespace {

constexpr const char* kMarker = "/tmp/golem-fuzz-marker";

/// Runs Module:Name(Args...) once, keeping its bindings; whether it
/// succeeded.  Exceptions are caught and dropped.
bool call(const char* module, const char* name, int arity, term_t args) {
    qid_t q = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG, PL_predicate(name, arity, module), args);
    const bool succeeded = PL_next_solution(q);
    PL_cut_query(q);
    return succeeded;
}

/// The text of a term (atom, string, or written), or "".
std::string text(term_t t) {
    char* s = nullptr;
    size_t len = 0;
    if (!PL_get_nchars(t, &len, &s, CVT_ATOM | CVT_STRING | CVT_WRITEQ | BUF_STACK | REP_UTF8)) return {};
    return std::string(s, len);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string file = "/tmp/golem-fuzz-domain-" + std::to_string(getpid()) + ".pl";
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    golem::Runtime::instance();
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(input.data(), static_cast<std::streamsize>(input.size()));
    }
    PL_STRINGS_MARK();
    fid_t frame = PL_open_foreign_frame();
    term_t load = PL_new_term_refs(4);
    if (PL_put_atom_chars(load, file.c_str()) && PL_put_atom_chars(load + 1, "golem_fuzz_domain") &&
        PL_put_nil(load + 2)) {
        qid_t q = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG,
                                PL_predicate("golem_load_domain", 4, "golem_embedding"), load);
        const bool loaded = PL_next_solution(q);
        // the exception term does not outlive the query: keep a copy
        record_t raised = !loaded && PL_exception(q) != 0 ? PL_record(PL_exception(q)) : nullptr;
        PL_cut_query(q);  // keeps the warnings the load bound
        term_t info = PL_new_term_refs(5);
        if (raised != nullptr) {
            (void)PL_recorded(raised, info);
            PL_erase(raised);
        }
        if (loaded) {
            std::string outcome = "warnings " + golem_fuzz::own_words(text(load + 3), input);
            term_t problem = PL_new_term_refs(2);
            if (PL_put_atom_chars(problem, "golem_fuzz_domain") && call("golem_embedding", "golem_native_problem", 2, problem))
                outcome += "; not progressable: " + golem_fuzz::own_words(text(problem + 1), input);
            term_t classes = PL_new_term_refs(2);
            if (PL_put_atom_chars(classes, "golem_fuzz_domain") && call("golem_symmetry", "static_classes", 2, classes))
                outcome += "; classes " + golem_fuzz::shape(text(classes + 1));
            golem_fuzz::note_outcome("loaded", outcome);
        } else if (raised != nullptr && call("golem_embedding", "golem_error_info", 5, info)) {
            golem_fuzz::note_outcome(text(info + 1), golem_fuzz::own_words(text(info + 4), input));
        } else {
            golem_fuzz::note_outcome("failed", "");
        }
    }
    PL_discard_foreign_frame(frame);
    PL_STRINGS_RELEASE();
    if (std::FILE* marker = std::fopen(kMarker, "r")) {
        std::fclose(marker);
        std::remove(kMarker);
        std::fprintf(stderr, "golem-fuzz-domain: loading the input created %s: the sandbox let code run\n", kMarker);
        std::abort();
    }
    return 0;
}
