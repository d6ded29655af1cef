/*  golem_search: fast, exact recovery and complete lookahead.

    Recovery (Section 4.2): the paper's listing tries every action
    sequence of length 1, 2, ... in declaration order and returns the
    first one after which the program terminates off-line.  Which actions
    are possible, and whether the program terminates, depend only on the
    world the sequence leads to (the true atoms of the fluents), not on
    how it got there.  So a breadth-first search over worlds, level by
    level, expanding each level's worlds in the order they were found and
    their actions in declaration order, meets the sequences of each length
    in the listing's order; and when a world was already met, the first
    path to it is lexicographically smaller than the later one and no
    longer, so every continuation of the later path is matched by an
    earlier continuation of the first.  The first sequence whose world
    passes the test is then exactly the listing's plan, and each world is
    expanded once.  A world is identified (which means computing every
    fluent there) only when its turn to be expanded comes: most worlds a
    search meets are on its last level, and testing them reads only the
    few fluents the program asks about.  A world met again on the last
    level is tested again and fails again, as it did the first time:
    golem_check_memo answers that, and any world that reads as a failed
    one did, without running the check again.
    Worlds that differ only by permuting interchangeable
    objects (golem_symmetry) are the same world here, by the same
    argument.  Worlds are identified by the native store
    (cpp/src/native/search.cpp), whatever the monitor's evaluator.

    The complete lookahead (terminates/3) is in golem_lookahead.
*/
:- module(golem_search,
          [ search_plan/5,            % +Prog, +S1, +Exo, -Result, +Ctx
            search_plan/6             % +Prog, +S1, +Exo, -Result, -Witness, +Ctx
          ]).

:- use_module(context).
:- use_module(evaluator).
:- use_module(transitions).
:- use_module(interpreters).
:- use_module(lookahead).
:- use_module(symmetry).
:- use_module(search_table).
:- use_module(check_memo).
:- use_module(situation_patterns, [history_dependent/1]).
:- use_module(library(lists)).
:- use_module(library(apply)).

% ---------------------------------------------------------------------------
% Recovery

%!  search_plan(+Prog, +S1, +Exo, -Result, +Ctx) is det.
%
%   Result is plan(Actions, Shortest), none (no plan within the length
%   bound), budget(Which, Limit) (the search stopped at a budget), or
%   reference (the fast search cannot run: use the listing's).  Exo is
%   exo(S, Actions): the situation before the disturbance and what it did
%   (for undo plans).  A domain whose clauses take situations apart
%   (golem_situation_patterns) gets the listing's search: two histories
%   to one world may differ to it.
search_plan(Prog, S1, Exo, Result, Ctx) :-
    search_plan(Prog, S1, Exo, Result, _, Ctx).

%!  search_plan(+Prog, +S1, +Exo, -Result, -Witness, +Ctx) is det.
%
%   As search_plan/5; Witness is the witness (golem_lookahead) that the
%   check of the plan's world left for Prog from there, when the
%   breadth-first search found the plan, else none.
search_plan(Prog, S1, Exo, Result, Witness, Ctx) :-
    ctx_recovery(Ctx, How),
    ctx_domain(Ctx, D),
    (   native_available,
        \+ history_dependent(D),         % worlds do not decide what holds
        native_context(S1, Ctx, NS1, NCtx)
    ->  (   How == undo_first,
            undo_plan(Exo, Prog, S1, Plan, Ctx)
        ->  Result = plan(Plan, false),
            Witness = none
        ;   breadth_first_plan(Prog, NS1, Found, NCtx),
            found_result(Found, Result, Witness)
        )
    ;   Result = reference,
        Witness = none
    ).

%   The search's result and the witness its plan's check left.
found_result(plan(Plan, Shortest, Witness), plan(Plan, Shortest), Witness).
found_result(none, none, none).
found_result(budget(Which, Limit), budget(Which, Limit), none).

breadth_first_plan(Prog, S1, Result, Ctx) :-
    ctx_domain(Ctx, D),
    ctx_max_recovery(Ctx, Bound),
    ctx_budget(Ctx, budget(Nodes, Seconds, _)),
    program_classes(D, Prog, Classes),
    get_time(Start),
    with_search_table(recovery, Classes, Search,
                      (   search_actions(Classes, D, Search, Symmetric),
                          with_search_check_memo(Search, Memo,
                                                 levels(1, Bound, S1, Prog, limits(Nodes, Seconds, Start),
                                                        search(Search, Symmetric, Memo), Ctx, Result))
                      )).

%   With interchangeable objects, and only ground primitive actions, the
%   table filters the actions (see sweep_actions/10).
search_actions(Classes, D, Search, Symmetric) :-
    (   Classes == []
    ->  Symmetric = false
    ;   table_actions(Search, D, Symmetric)
    ).

%   Level 1 expands the root S1; each later level the entries the one
%   before kept (golem_search_table keeps them: an expanded world and an
%   action each, so that a search of depth k, which meets most of its
%   worlds on its last two levels, does not hold their situations).  An
%   entry's situation is made again, from its expanded world's, when its
%   turn to be expanded comes.
levels(Level, Bound, S1, Prog, Limits, Search, Ctx, Result) :-
    Search = search(Table, _, _),
    (   Level > Bound
    ->  Result = none
    ;   Level =:= 1
    ->  search_depth(Table, 1),
        keep_for(1, Bound, Keep),
        expand_world(S1, -1, 0, Prog, Limits, Search, Ctx, Keep, Found),
        next_level(Found, 1, Bound, S1, Prog, Limits, Search, Ctx, Result)
    ;   start_level(Table, Count),
        (   Count =:= 0
        ->  Result = none
        ;   search_depth(Table, Level),
            keep_for(Level, Bound, Keep),
            expand_entries(0, Count, Prog, Limits, Search, Ctx, Keep, Found),
            next_level(Found, Level, Bound, S1, Prog, Limits, Search, Ctx, Result)
        )
    ).

%   After a level that found nothing (continue), the next one.
next_level(Found, Level, Bound, S1, Prog, Limits, Search, Ctx, Result) :-
    (   Found == continue
    ->  Level1 is Level + 1,
        levels(Level1, Bound, S1, Prog, Limits, Search, Ctx, Result)
    ;   Result = Found
    ).

%   Whether the worlds a level tests make the next level (next_level) or
%   the search ends with this one (last_level): then they are not kept.
keep_for(Level, Bound, Keep) :-
    (   Level < Bound
    ->  Keep = next_level
    ;   Keep = last_level
    ).

%   Expands the current level's entries I.. in order, each world once (a
%   world met before has had, or will have, its continuations met from
%   its first path); Found is continue, or the result.
expand_entries(I, Count, Prog, Limits, Search, Ctx, Keep, Found) :-
    (   I >= Count
    ->  Found = continue
    ;   Search = search(Table, _, _),
        level_entry(Table, I, Parent, ActionNumber, step(A, ParentS)),
        successor(A, ParentS, S, Ctx),
        expand_world(S, Parent, ActionNumber, Prog, Limits, Search, Ctx, Keep, Found0),
        (   Found0 == continue
        ->  I1 is I + 1,
            expand_entries(I1, Count, Prog, Limits, Search, Ctx, Keep, Found)
        ;   Found = Found0
        )
    ).

%   Expands the world of S, reached from expanded world Parent by the
%   action numbered ActionNumber, unless it was met before.
expand_world(S, Parent, ActionNumber, Prog, Limits, Search, Ctx, Keep, Found) :-
    Search = search(Table, Symmetric, _),
    (   \+ new_world(Table, S)
    ->  Found = continue
    ;   expanded_world(Table, S, Parent, ActionNumber, Expanded),
        (   Symmetric == true
        ->  sweep_actions(0, unknown, Expanded, S, Prog, Limits, Search, Ctx, Keep, Found)
        ;   possible_actions(S, Ctx, Actions),
            try_actions(Actions, Expanded, S, Prog, Limits, Search, Ctx, Keep, Found)
        )
    ).

%   Without interchangeable objects: the primitive actions possible in S,
%   in declaration order, each once for each way it is possible (as the
%   listing meets them).
possible_actions(S, Ctx, Actions) :-
    ctx_domain(Ctx, D),
    findall(A, ( D:primitive_action(A), possible(A, S, Ctx) ), Actions).

%   Tries the actions possible in S, expanded world Expanded, in order:
%   each is counted against the budgets; the world it leads to is tested
%   (failed by the memo before it is made where the memo can tell, or
%   made and checked), and kept for the next level if it fails.
try_actions([], _, _, _, _, _, _, _, continue).
try_actions([A|As], Expanded, S, Prog, Limits, Search, Ctx, Keep, Found) :-
    Search = search(Table, _, Memo),
    (   over_budget(Limits, Search, Over)
    ->  Found = Over
    ;   remembered_failure_after(Memo, S, A)
    ->  kept(Keep, Table, Expanded, A),
        try_actions(As, Expanded, S, Prog, Limits, Search, Ctx, Keep, Found)
    ;   tested(A, Expanded, S, Prog, Search, Ctx, Found0),
        (   Found0 == continue
        ->  kept(Keep, Table, Expanded, A),
            try_actions(As, Expanded, S, Prog, Limits, Search, Ctx, Keep, Found)
        ;   Found = Found0
        )
    ).

%   With interchangeable objects (ground actions only): the candidate
%   actions of S's world, in declaration order, without those that name
%   an interchangeable object where an earlier action names another one
%   of its group: swapping the two leaves the world as it is, so the
%   earlier action leads to the same world up to the swap, and it is met
%   first.  (Trying a ground action once per way its precondition holds
%   only repeats a world already tested.)  They are tried as
%   try_actions/9 tries the possible ones, each precondition checked when
%   its turn comes; the search table's sweep goes through those the memo
%   answers for in C++ (preconditions it knows false passed, worlds it
%   fails counted, kept and passed, in the same order), and only the
%   others come back here.  From is the index of the next candidate;
%   FromPossible is true when it is known possible.
sweep_actions(From, FromPossible, Expanded, S, Prog, Limits, Search, Ctx, Keep, Found) :-
    Search = search(Table, _, Memo),
    sweep(Table, Memo, S, Expanded, Keep, Limits, From, FromPossible, Stop),
    swept(Stop, Expanded, S, Prog, Limits, Search, Ctx, Keep, Found).

swept(done, _, _, _, _, _, _, _, continue).
swept(nodes, _, _, _, limits(Nodes, _, _), _, _, _, budget(nodes, Nodes)).
swept(seconds, _, _, _, limits(_, Seconds, _), _, _, _, budget(seconds, Seconds)).
swept(possible(I, Rank, A), Expanded, S, Prog, Limits, Search, Ctx, Keep, Found) :-
    Search = search(_, _, Memo),
    (   remembered_possible(Memo, Rank, S, possible(A, S, Ctx))
    ->  sweep_actions(I, true, Expanded, S, Prog, Limits, Search, Ctx, Keep, Found)
    ;   I1 is I + 1,
        sweep_actions(I1, unknown, Expanded, S, Prog, Limits, Search, Ctx, Keep, Found)
    ).
swept(check(I, A), Expanded, S, Prog, Limits, Search, Ctx, Keep, Found) :-
    tested(A, Expanded, S, Prog, Search, Ctx, Found0),
    (   Found0 == continue
    ->  Search = search(Table, _, _),
        kept(Keep, Table, Expanded, A),
        I1 is I + 1,
        sweep_actions(I1, unknown, Expanded, S, Prog, Limits, Search, Ctx, Keep, Found)
    ;   Found = Found0
    ).

%   The world A leads to from S is made and checked: Found is the plan
%   to it, with the witness the check found, when the program terminates
%   off-line from there, else continue.
tested(A, Expanded, S, Prog, search(Table, _, Memo), Ctx, Found) :-
    successor(A, S, S2, Ctx),
    (   remembered_check(Memo, S2, terminates(Prog, S2, Witness, Ctx))
    ->  expanded_plan(Table, Expanded, Before),
        append(Before, [A], Plan),
        Found = plan(Plan, true, Witness)
    ;   Found = continue
    ).

kept(next_level, Table, Expanded, A) :-
    keep_entry(Table, Expanded, A).
kept(last_level, _, _, _).

%   Counts the situation about to be tested against the budgets.
over_budget(limits(Nodes, Seconds, Start), search(Table, _, _), Over) :-
    (   \+ within_node_budget(Table, Nodes)
    ->  Over = budget(nodes, Nodes)
    ;   Seconds > 0,
        get_time(Now),
        Now - Start > Seconds
    ->  Over = budget(seconds, Seconds)
    ).

% ---------------------------------------------------------------------------
% Undo plans (footnote 8)

%   When the domain declares undo(Action, S, Undo) (the actions that take
%   the world back from do(Action, S) to S), the disturbance is undone by
%   undoing its actions in reverse order.  Used when it is possible and
%   the program terminates after it.
undo_plan(exo(S, S1), Prog, S1, Plan, Ctx) :-
    ctx_domain(Ctx, D),
    current_predicate(D:undo/3),
    situation_actions(S, Before, Ctx),
    situation_actions(S1, After, Ctx),
    append(Before, ExoActions, After),
    ExoActions \== [],
    undo_steps(ExoActions, S, D, Ctx, [], Plan),
    Plan \== [],
    foldl(advance_possible(Ctx), Plan, S1, S2),
    terminates(Prog, S2, Ctx).

undo_steps([], _, _, _, Plan, Plan).
undo_steps([A|As], S, D, Ctx, Acc, Plan) :-
    once(D:undo(A, S, Undo)),
    successor(A, S, S1, Ctx),
    append(Undo, Acc, Acc1),
    undo_steps(As, S1, D, Ctx, Acc1, Plan).

advance_possible(Ctx, A, S0, S) :-
    once(possible(A, S0, Ctx)),
    successor(A, S0, S, Ctx).
