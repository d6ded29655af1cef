// The process-wide embedded SWI-Prolog: started once, on first use, with
// golem's Prolog sources loaded; safe to ask for from any thread.
#pragma once

#include <filesystem>
#include <string>

namespace golem {

/// The embedded Prolog engine of this process.
///
/// The first call to instance() starts SWI-Prolog (never with the
/// application's argv) and loads golem's semantics; every call makes
/// sure the calling thread has a Prolog engine attached, so any thread
/// may use golem objects.  The Prolog sources are looked for in
/// $GOLEM_PROLOG_DIR, then in ../share/golem/prolog relative to the
/// directory holding the golem library or executable (true both of the
/// build tree and of an installation), then in the installation
/// directory golem was configured with.
class Runtime {
public:
    /// The runtime, started if need be; attaches an engine to the
    /// calling thread if it has none.  Throws golem::Error when Prolog
    /// cannot start or the sources cannot be found.
    static Runtime& instance();

    /// The directory holding golem.pl and golem/ (the Prolog sources).
    const std::filesystem::path& prolog_dir() const noexcept { return prolog_dir_; }

    Runtime(const Runtime&) = delete;
    Runtime& operator=(const Runtime&) = delete;

private:
    Runtime();
    ~Runtime() = default;
    std::filesystem::path prolog_dir_;
};

}  // namespace golem
