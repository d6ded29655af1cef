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
          [ search_plan/5             % +Prog, +S1, +Exo, -Result, +Ctx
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
    ctx_recovery(Ctx, How),
    ctx_domain(Ctx, D),
    (   native_available,
        \+ history_dependent(D),         % worlds do not decide what holds
        native_context(S1, Ctx, NS1, NCtx)
    ->  (   How == undo_first,
            undo_plan(Exo, Prog, S1, Plan, Ctx)
        ->  Result = plan(Plan, false)
        ;   breadth_first_plan(Prog, NS1, Result, NCtx)
        )
    ;   Result = reference
    ).

breadth_first_plan(Prog, S1, Result, Ctx) :-
    ctx_domain(Ctx, D),
    ctx_max_recovery(Ctx, Bound),
    ctx_budget(Ctx, budget(Nodes, Seconds, _)),
    program_classes(D, Prog, Classes),
    get_time(Start),
    with_search_table(recovery, Classes, Search,
                      (   search_actions(Classes, D, Search, Symmetric),
                          with_check_memo(Memo,
                                          levels(1, Bound, [root(S1)], Prog, limits(Nodes, Seconds, Start),
                                                 search(Search, Symmetric, Memo), Ctx, Result))
                      )).

%   With interchangeable objects, and only ground primitive actions, the
%   table filters the actions (see successors/4).
search_actions(Classes, D, Search, Symmetric) :-
    (   Classes == []
    ->  Symmetric = false
    ;   table_actions(Search, D, Symmetric)
    ).

levels(Level, Bound, Frontier, Prog, Limits, Search, Ctx, Result) :-
    (   Level > Bound
    ->  Result = none
    ;   Frontier == []
    ->  Result = none
    ;   Search = search(Table, _, _),
        search_depth(Table, Level),
        (   Level < Bound
        ->  Keep = next_level
        ;   Keep = last_level
        ),
        expand(Frontier, Prog, Limits, Search, Ctx, Keep, [], Next, Found),
        (   Found \== continue
        ->  Result = Found
        ;   reverse(Next, Level1Frontier),
            Level1 is Level + 1,
            levels(Level1, Bound, Level1Frontier, Prog, Limits, Search, Ctx, Result)
        )
    ).

%   A level is a list of entries, in the order their worlds were met:
%   root(S), or e(A, x(S, Entry)) for the world action A leads to from
%   the world S of an expanded Entry.  An entry does not hold its own
%   situation: a search of depth k meets most of its worlds on its last
%   two levels, and their situations (native nodes, with the fluents
%   their tests computed) would be most of its memory.  An entry's
%   situation is made again when its turn to be expanded comes.

%   Expands a level's entries in order, each world once (a world met
%   before has had, or will have, its continuations met from its first
%   path); Found is continue, or the result.  Keep says whether the
%   worlds tested make the next level (next_level) or the search ends
%   with this one (last_level): then they are not kept.
expand([], _, _, _, _, _, Next, Next, continue).
expand([Entry|Rest], Prog, Limits, Search, Ctx, Keep, Next0, Next, Found) :-
    Search = search(Table, _, _),
    entry_situation(Entry, S, Ctx),
    (   \+ new_world(Table, S)
    ->  expand(Rest, Prog, Limits, Search, Ctx, Keep, Next0, Next, Found)
    ;   successors(S, Search, Ctx, Known, Actions),
        try_actions(Actions, Known, x(S, Entry), Prog, Limits, Search, Ctx, Keep, Next0, Next1, Found0),
        (   Found0 == continue
        ->  expand(Rest, Prog, Limits, Search, Ctx, Keep, Next1, Next, Found)
        ;   Next = Next1, Found = Found0
        )
    ).

entry_situation(root(S), S, _).
entry_situation(e(A, x(Parent, _)), S, Ctx) :-
    successor(A, Parent, S, Ctx).

%   The actions from the root to Entry, first first.
entry_plan(Entry, Plan) :-
    entry_plan(Entry, [], Plan).

entry_plan(root(_), Plan, Plan).
entry_plan(e(A, x(_, Parent)), Plan0, Plan) :-
    entry_plan(Parent, [A|Plan0], Plan).

%   Actions are known possible in the world S of the expanded entry
%   x(S, Entry) (Known = possible) or candidates (Known = candidate: each
%   is checked here, when its turn comes, so that a search that ends
%   early never checks the rest).
try_actions([], _, _, _, _, _, _, _, Next, Next, continue).
try_actions([A|As], Known, Expanded, Prog, Limits, Search, Ctx, Keep, Next0, Next, Found) :-
    Expanded = x(S, _),
    (   possible_action(Known, A, S, Ctx)
    ->  successor(A, S, S2, Ctx),
        (   over_budget(Limits, Search, Over)
        ->  Found = Over, Next = Next0
        ;   Search = search(_, _, Memo),
            remembered_check(Memo, S2, terminates(Prog, S2, Ctx))
        ->  entry_plan(e(A, Expanded), Plan),
            Found = plan(Plan, true), Next = Next0
        ;   kept(Keep, e(A, Expanded), Next0, Next1),
            try_actions(As, Known, Expanded, Prog, Limits, Search, Ctx, Keep, Next1, Next, Found)
        )
    ;   try_actions(As, Known, Expanded, Prog, Limits, Search, Ctx, Keep, Next0, Next, Found)
    ).

kept(next_level, Entry, Next, [Entry|Next]).
kept(last_level, _, Next, Next).

possible_action(possible, _, _, _).
possible_action(candidate, A, S, Ctx) :-
    once(possible(A, S, Ctx)).

%   Counts the situation about to be tested against the budgets.
over_budget(limits(Nodes, Seconds, Start), search(Table, _, _), Over) :-
    (   \+ within_node_budget(Table, Nodes)
    ->  Over = budget(nodes, Nodes)
    ;   Seconds > 0,
        get_time(Now),
        Now - Start > Seconds
    ->  Over = budget(seconds, Seconds)
    ).

%   The primitive actions to try in S, in declaration order.  Without
%   interchangeable objects: those possible in S, each once for each way
%   it is possible (as the listing meets them).  With them (ground
%   actions only): candidates, whose preconditions try_actions/11 checks,
%   without those that name an interchangeable object where an earlier
%   action names another one of its group: swapping the two leaves the
%   world as it is, so the earlier action leads to the same world up to
%   the swap, and it is met first.  (Trying a ground action once per way
%   its precondition holds only repeats a world already tested.)
successors(S, search(Table, Symmetric, _), Ctx, Known, Actions) :-
    (   Symmetric == true
    ->  Known = candidate,
        candidate_actions(Table, S, Actions)
    ;   Known = possible,
        ctx_domain(Ctx, D),
        findall(A, ( D:primitive_action(A), possible(A, S, Ctx) ), Actions)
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
