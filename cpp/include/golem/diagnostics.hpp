// Counts that show what the native fluent store holds, for tests,
// benchmarks and applications watching their memory.
#pragma once

#include <cstddef>

namespace golem {

/// What the native evaluator's store holds.
struct NativeStoreStatistics {
    std::size_t live_nodes = 0;      ///< situations not yet reclaimed
    std::size_t created_nodes = 0;   ///< situations ever made
    std::size_t live_lists = 0;      ///< distinct fluent atom lists alive (shared between situations)
    std::size_t computed_lists = 0;  ///< atom lists computed by running a domain's axioms
    std::size_t list_table_entries = 0; ///< entries of the table that shares equal lists: the live lists and dead ones not yet swept (at most about twice the most lists alive at once, plus 1,024)
    std::size_t probed_atoms = 0;    ///< ground atoms answered by running their axioms for that atom alone
    std::size_t unmade_failures = 0; ///< worlds a recovery search tested and the memo of failed checks failed without making their situations
    std::size_t remembered_atoms = 0; ///< ground atoms of such worlds answered by what their axioms answered for worlds that read alike
    std::size_t framed_lists = 0;     ///< atom lists whose successor-state axiom's frame (the parent's atoms its tests A \= P keep) was carried over in C++, its effects alone run in Prolog
    std::size_t signature_collisions = 0; ///< times a search ordered a class's members in a world by comparing their signatures, because two different ones had one hash
};

/// The store's counts.  With collect_garbage, Prolog's atom garbage
/// collector runs first, so that situations no one refers to any more
/// (those only an abandoned search reached) are reclaimed before counting.
NativeStoreStatistics native_store_statistics(bool collect_garbage = false);

}  // namespace golem
