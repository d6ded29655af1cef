#include "golem/runtime.hpp"

#include <SWI-Prolog.h>
#include <dlfcn.h>

#include <array>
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

fs::path find_prolog_dir() {
    std::vector<fs::path> tried;
    if (const char* env = std::getenv("GOLEM_PROLOG_DIR"); env != nullptr && *env != '\0') {
        if (holds_sources(env)) return fs::path(env);
        throw Error(std::string("GOLEM_PROLOG_DIR=") + env + " does not hold golem's Prolog sources (golem/embedding.pl)");
    }
    const fs::path beside = own_binary_dir() / ".." / "share" / "golem" / "prolog";
    for (const fs::path& dir : {beside, fs::path(GOLEM_INSTALL_PROLOG_DIR)}) {
        if (holds_sources(dir)) return fs::weakly_canonical(dir);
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

void load_semantics(const fs::path& dir) {
    detail::Frame frame;
    detail::Args a(1);
    detail::put_atom(a[0], (dir / "golem" / "embedding.pl").string());
    static predicate_t use_module = detail::predicate("user", "use_module", 1);
    detail::call_det(use_module, a.base(), "loading golem's Prolog sources");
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

Runtime::Runtime() : prolog_dir_(find_prolog_dir()) {
    // Never the application's argv: libswipl exits on options it does
    // not know.  --no-signals leaves the application's signal handlers
    // alone; -f none skips the user's init file.
    std::array<std::string, 7> args{GOLEM_SWIPL_ARGV0, "-q", "--no-signals", "--no-packs", "-f", "none", ""};
    std::array<char*, 7> argv{};
    for (std::size_t i = 0; i + 1 < args.size(); ++i) argv[i] = args[i].data();
    argv[6] = nullptr;
    if (!PL_initialise(6, argv.data())) throw Error("cannot start SWI-Prolog");
    native::register_predicates();
    detail::install_interrupt_handler();
    load_semantics(prolog_dir_);
}

Runtime& Runtime::instance() {
    static Runtime runtime;  // started once, by the first caller
    detail::attach_engine_to_this_thread();
    return runtime;
}

}  // namespace golem
