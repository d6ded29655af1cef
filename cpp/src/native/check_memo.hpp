// Internal: the memo of failed checks (check_memo.cpp), as the native
// search table's sweep over a world's actions (search.cpp) asks it.
#pragma once

#include <SWI-Prolog.h>

#include <cstdint>
#include <memory>
#include <optional>

#include "native/store_internal.hpp"

namespace golem::native {

/// Failed checks and candidate actions' preconditions of one search,
/// remembered by what they read of their worlds.
class CheckMemo;

/// Where an action table (search.cpp) keeps what its actions'
/// preconditions and axioms answered between the searches sharing it.
class ActionAnswersShelf;
std::shared_ptr<ActionAnswersShelf> new_action_answers_shelf();

/// The shelf of the action table of the search a Prolog handle names
/// (null when the search has no action table): false with an exception
/// pending when the handle names no search.  In search.cpp.
bool action_answers_shelf(term_t search, std::shared_ptr<ActionAnswersShelf>* shelf);

/// The memo a Prolog handle names (golem_native_memo_begin/1,2), or null.
CheckMemo* find_check_memo(term_t handle);

/// An action's term, put on Prolog's stack only when first asked for: a
/// sweep goes through thousands of candidate actions, and most are
/// answered by the memo without their term.
class ActionTerm {
public:
    explicit ActionTerm(term_t made) : term_(made) {}
    explicit ActionTerm(record_t recorded) : record_(recorded) {}
    /// The term; 0 with an exception pending when it cannot be made.
    term_t get() {
        if (term_ == 0) {
            const term_t t = PL_new_term_ref();
            if (t == 0 || !PL_recorded(record_, t)) return 0;
            term_ = t;
        }
        return term_;
    }

private:
    record_t record_ = nullptr;
    term_t term_ = 0;
};

/// Whether the world of do(action, parent), a situation not made, answers
/// as the world of a failed check did (false also when that cannot be
/// told without making it, or with a Prolog exception pending).  With the
/// action's rank in the search, what the axioms answer at do(action,
/// parent) is remembered by what they read of the parent (and answered
/// so for parents that read alike).
bool fails_after(CheckMemo& memo, internal::Node* parent, ActionTerm& action, std::optional<std::uint32_t> rank);

/// Whether the action of rank `rank` (the search's action table) is
/// possible in n's world, when n answers as a world where that was found
/// did; empty when not known (or with a Prolog exception pending).
std::optional<bool> known_possible(const CheckMemo& memo, std::uint32_t rank, internal::Node* n);

}  // namespace golem::native
