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

#include "golem/diagnostics.hpp"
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

/// While one is alive on a thread, the searches begun on that thread take
/// every member signature's hash to be the same, so that each world's
/// members are ordered by the comparison of their signatures that a
/// collision of two hashes needs: for the test of that order.
class SignatureHashesCollide {
public:
    SignatureHashesCollide();
    ~SignatureHashesCollide();
    SignatureHashesCollide(const SignatureHashesCollide&) = delete;
    SignatureHashesCollide& operator=(const SignatureHashesCollide&) = delete;

private:
    bool previous_;
};

/// Registers the foreign predicates; called once, before golem's Prolog
/// sources are loaded.
void register_predicates();

/// The store's counts (golem/diagnostics.hpp says what each is).
NativeStoreStatistics statistics();

}  // namespace golem::native
