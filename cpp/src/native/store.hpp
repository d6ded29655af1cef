// Internal: the native fluent store.  A situation is a node of a C++ tree
// (do(Action, Parent)); the true atoms of each primitive fluent at a node
// are computed once, on first use, by running the domain's own
// successor-state axioms for do(Action, Parent) against the parent's
// atoms held here, and kept in the order those axioms produce them (a
// few ground atoms asked first are answered by the axioms for each atom
// alone: ground_holds in store.cpp).  Equal atom lists are shared.  Prolog sees a node as the term
// '$golem_sit'(Blob); the foreign predicates below are its interface
// (module golem_native, used by prolog/golem/native.pl).
#pragma once

#include <cstddef>
#include <functional>

#include "golem/observer.hpp"

namespace golem::native {

/// While one is alive on a thread, the searches on that thread tell it
/// how far they have got (SearchProgress); the previous one is restored
/// when it ends.
class ProgressScope {
public:
    explicit ProgressScope(std::function<void(const SearchProgress&)> sink);
    ~ProgressScope();
    ProgressScope(const ProgressScope&) = delete;
    ProgressScope& operator=(const ProgressScope&) = delete;

private:
    std::function<void(const SearchProgress&)> sink_;
    const std::function<void(const SearchProgress&)>* previous_;
};

/// Registers the foreign predicates; called once, before golem's Prolog
/// sources are loaded.
void register_predicates();

/// Counts for tests and benchmarks.
struct StoreStatistics {
    std::size_t live_nodes = 0;       ///< nodes not yet reclaimed
    std::size_t created_nodes = 0;    ///< nodes ever made
    std::size_t live_lists = 0;       ///< distinct atom lists alive (shared)
    std::size_t computed_lists = 0;   ///< lists computed by running axioms
    std::size_t probed_atoms = 0;     ///< ground atoms answered by running their axioms alone
};
StoreStatistics statistics();

}  // namespace golem::native
