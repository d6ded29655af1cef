// libFuzzer target: loading a domain from text.  Each input is written to
// one file and loaded into one module (each load replaces the last), then
// the load-time analyses run on it (progression, symmetry classes).
#include <SWI-Prolog.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "golem/golem.hpp"

namespace {

/// Runs Module:Name(Args...) once, discarding results and exceptions.
void call(const char* module, const char* name, int arity, term_t args) {
    qid_t q = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG, PL_predicate(name, arity, module), args);
    (void)PL_next_solution(q);
    PL_close_query(q);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string file = "/tmp/golem-fuzz-domain-" + std::to_string(getpid()) + ".pl";
    golem::Runtime::instance();
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    fid_t frame = PL_open_foreign_frame();
    term_t load = PL_new_term_refs(3);
    if (PL_put_atom_chars(load, file.c_str()) && PL_put_atom_chars(load + 1, "golem_fuzz_domain")) {
        qid_t q = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG,
                                PL_predicate("golem_load_domain", 3, "golem_embedding"), load);
        const bool loaded = PL_next_solution(q);
        PL_close_query(q);
        if (loaded) {
            term_t problem = PL_new_term_refs(2);
            if (PL_put_atom_chars(problem, "golem_fuzz_domain")) call("golem_embedding", "golem_native_problem", 2, problem);
            term_t classes = PL_new_term_refs(2);
            if (PL_put_atom_chars(classes, "golem_fuzz_domain")) call("golem_symmetry", "static_classes", 2, classes);
        }
    }
    PL_discard_foreign_frame(frame);
    return 0;
}
