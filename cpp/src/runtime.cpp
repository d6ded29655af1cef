#include "golem/runtime.hpp"

#include <SWI-Prolog.h>
#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <string>
#include <system_error>
#include <vector>

#include "golem/error.hpp"
#include "native/store.hpp"
#include "prolog.hpp"

namespace golem {
namespace {

namespace fs = std::filesystem;

bool holds_sources(const fs::path& dir) {
    std::error_code ec;
    return !dir.empty() && fs::exists(dir / "golem" / "embedding.pl", ec);
}

/// The directory of the file (executable or shared library) this code
/// was linked into.
fs::path own_binary_dir() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&own_binary_dir), &info) != 0 && info.dli_fname != nullptr &&
        info.dli_fname[0] == '/')
        return fs::path(info.dli_fname).parent_path();
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

/// Where golem's Prolog lives: the sources, and the compiled state saved
/// beside them when golem was built (share/golem/golem.prc), if it can be
/// used.
struct PrologFiles {
    fs::path sources;  ///< the directory holding golem.pl and golem/
    fs::path state;    ///< empty: compile the sources
};

fs::file_time_type modified(const fs::path& file) {
    std::error_code ec;
    const auto time = fs::last_write_time(file, ec);
    return ec ? fs::file_time_type::max() : time;
}

/// The file libswipl was loaded from (a state saved by another SWI-Prolog
/// cannot be restored).
fs::path libswipl_file() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&PL_initialise), &info) != 0 && info.dli_fname != nullptr)
        return fs::path(info.dli_fname);
    return {};
}

/// `state` if it is newer than every Prolog source under `sources` and
/// than libswipl; otherwise empty, and the sources are compiled.  A
/// source edited after the build is so never shadowed by the state.
fs::path usable_state(const fs::path& state, const fs::path& sources) {
    std::error_code ec;
    if (!fs::is_regular_file(state, ec)) return {};
    const auto saved = modified(state);
    const fs::path library = libswipl_file();
    if (library.empty() || modified(library) > saved) return {};
    for (auto it = fs::recursive_directory_iterator(sources, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec))
        if (it->path().extension() == ".pl" && modified(it->path()) > saved) return {};
    return ec ? fs::path() : state;
}

PrologFiles find_prolog_files() {
    std::vector<fs::path> tried;
    if (const char* env = std::getenv("GOLEM_PROLOG_DIR"); env != nullptr && *env != '\0') {
        // sources named by hand are compiled as they are
        if (holds_sources(env)) return {fs::path(env), {}};
        throw Error(std::string("GOLEM_PROLOG_DIR=") + env + " does not hold golem's Prolog sources (golem/embedding.pl)");
    }
    const fs::path beside = own_binary_dir() / ".." / "share" / "golem" / "prolog";
    for (const fs::path& dir : {beside, fs::path(GOLEM_INSTALL_PROLOG_DIR)}) {
        if (holds_sources(dir)) {
            const fs::path sources = fs::weakly_canonical(dir);
            return {sources, usable_state(dir.parent_path() / "golem.prc", sources)};
        }
        tried.push_back(dir);
    }
    std::string message = "cannot find golem's Prolog sources; looked in:";
    for (const auto& dir : tried) message += " " + dir.string();
    throw Error(message + " (set GOLEM_PROLOG_DIR to the directory holding golem.pl)");
}

/// Destroys the Prolog engine a thread attached, when the thread ends.
struct ThreadEngine {
    bool attached = false;
    ~ThreadEngine() {
        if (attached) PL_thread_destroy_engine();
    }
};

/// How many error messages SWI-Prolog has printed so far.
long printed_errors() {
    detail::Frame frame;
    detail::Args a(2);
    detail::put_atom(a[0], "errors");
    static predicate_t statistics = detail::predicate("system", "statistics", 2);
    detail::call_det(statistics, a.base(), "counting SWI-Prolog's error messages");
    long count = 0;
    if (!PL_get_long(a[1], &count)) throw PrologError("statistics(errors, N) gave no integer");
    return count;
}

/// Compiles golem's Prolog sources.  SWI-Prolog prints a syntax error in
/// one of them and loads the rest without the clause; golem would then
/// run with part of its semantics missing, so that is an error here.
void load_semantics(const fs::path& dir) {
    const long errors_before = printed_errors();
    detail::Frame frame;
    detail::Args a(1);
    detail::put_atom(a[0], (dir / "golem" / "embedding.pl").string());
    static predicate_t use_module = detail::predicate("user", "use_module", 1);
    detail::call_det(use_module, a.base(), "loading golem's Prolog sources");
    if (printed_errors() != errors_before)
        throw Error("golem's Prolog sources under " + dir.string() +
                    " did not compile (the errors are printed above)");
}

}  // namespace

namespace detail {
void attach_engine_to_this_thread() {
    thread_local ThreadEngine engine;
    if (PL_thread_self() != -1) return;
    if (PL_thread_attach_engine(nullptr) < 0) throw Error("cannot attach a Prolog engine to this thread");
    engine.attached = true;
}
}  // namespace detail

Runtime::Runtime() {
    const PrologFiles files = find_prolog_files();
    prolog_dir_ = files.sources;
    // Never the application's argv: libswipl exits on options it does
    // not know.  --no-signals leaves the application's signal handlers
    // alone; -f none skips the user's init file; -x starts from golem's
    // compiled state.
    std::vector<std::string> args{GOLEM_SWIPL_ARGV0, "-q", "--no-signals", "--no-packs", "-f", "none"};
    if (!files.state.empty()) {
        args.emplace_back("-x");
        args.push_back(files.state.string());
    }
    std::vector<char*> argv;
    for (auto& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    if (!PL_initialise(static_cast<int>(args.size()), argv.data())) throw Error("cannot start SWI-Prolog");
    native::register_predicates();
    detail::install_interrupt_handler();
    if (files.state.empty()) load_semantics(prolog_dir_);
}

Runtime& Runtime::instance() {
    static Runtime runtime;  // started once, by the first caller
    detail::attach_engine_to_this_thread();
    return runtime;
}

}  // namespace golem
