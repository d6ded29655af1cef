/*  golem_check_memo: failed checks remembered by what they read.

    Section 4.2's Recover tests world after world: does the rest of the
    program terminate off-line from here?  Such a check is a
    deterministic Prolog run whose only input from its world is the
    answers to the fluent questions it asks there (what it asks of the
    situations it reaches from the world follows from those).  A world
    that answers the same questions, in the order they come, as the world
    of a failed check did, fails the check too, and is told so by store
    lookups alone (cpp/src/native/check_memo.cpp), even before the
    situation is made.  A check that reads
    more than its world (a history, a search of its own) or raises an
    exception is not remembered.  Only the native store's situations can
    be watched: elsewhere every check runs.

    The same memo keeps, by the same principle, whether the search's
    candidate actions are possible (remembered_possible/4, both outcomes)
    and what a ground atom's axioms answer at do(A, S) (by what they read
    of S), so that a tested world can be failed before its situation is
    made (remembered_failure_after/3; docs/design.md, "Failed checks
    remembered").  Those two depend on the domain alone, not on the
    remaining program: a search's memo (with_search_check_memo/3) starts
    with what earlier searches sharing its action table learnt of them.
*/
:- module(golem_check_memo,
          [ with_check_memo/2,        % -Memo, :Goal
            with_search_check_memo/3, % +Search, -Memo, :Goal
            remembered_check/3,       % +Memo, +S, :Check
            remembered_failure_after/3, % +Memo, +S, +A
            remembered_possible/4     % +Memo, +Rank, +S, :Possible
          ]).

:- meta_predicate
    with_check_memo(-, 0),
    with_search_check_memo(+, -, 0),
    remembered_check(+, +, 0),
    remembered_possible(+, +, +, 0).

%!  with_check_memo(-Memo, :Goal) is semidet.
%
%   Goal runs with a fresh Memo, gone afterwards however Goal ends.
with_check_memo(Memo, Goal) :-
    setup_call_cleanup(
        golem_native:golem_native_memo_begin(Memo),
        Goal,
        golem_native:golem_native_memo_end(Memo)).

%!  with_search_check_memo(+Search, -Memo, :Goal) is semidet.
%
%   As with_check_memo/2, for the search table Search: Memo starts with
%   what the preconditions and axioms of the search's actions answered in
%   earlier searches that shared its action table (they depend on the
%   domain alone, unlike failed checks, which are the remaining
%   program's), and keeps what it learns for later ones.
with_search_check_memo(Search, Memo, Goal) :-
    setup_call_cleanup(
        golem_native:golem_native_memo_begin(Search, Memo),
        Goal,
        golem_native:golem_native_memo_end(Memo)).

%!  remembered_check(+Memo, +S, :Check) is semidet.
%
%   Check (a semidet goal about S, the same for every S of one Memo)
%   succeeds: run and remembered if it fails, unless S's world answers as
%   a remembered failure's did.
remembered_check(Memo, S, Check) :-
    (   S = '$golem_sit'(Node)
    ->  \+ golem_native:golem_native_memo_fails(Memo, Node),
        setup_call_cleanup(
            golem_native:golem_native_memo_record(Memo, Node),
            (   call(Check) -> Outcome = holds ; Outcome = fails ),
            golem_native:golem_native_memo_recorded(Memo, Outcome)),
        Outcome == holds
    ;   call(Check)
    ).

%!  remembered_possible(+Memo, +Rank, +S, :Possible) is semidet.
%
%   Possible (whether the search's action of rank Rank is possible in S,
%   a semidet goal) succeeds; run, and its outcome remembered either way
%   by what it read of S's world, so that the search table's sweep
%   (golem_search_table:sweep/9) answers it for worlds that read alike.
remembered_possible(Memo, Rank, S, Possible) :-
    (   S = '$golem_sit'(Node)
    ->  setup_call_cleanup(
            golem_native:golem_native_memo_record_possible(Memo, Node, Rank),
            (   once(Possible) -> Outcome = holds ; Outcome = fails ),
            golem_native:golem_native_memo_recorded(Memo, Outcome)),
        Outcome == holds
    ;   once(Possible)
    ).

%!  remembered_failure_after(+Memo, +S, +A) is semidet.
%
%   The world of do(A, S) answers as a remembered failure's did, told by
%   asking S's atoms, without making do(A, S) (where that cannot be told
%   so, this fails, and remembered_check/3 on the made situation tells).
%   A search's worlds are mostly failed this way: making a situation
%   costs more than the few questions the memo asks.
remembered_failure_after(Memo, '$golem_sit'(Node), A) :-
    golem_native:golem_native_memo_fails_after(Memo, Node, A, none).
