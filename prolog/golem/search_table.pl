/*  golem_search_table: what a breadth-first search has met.

    Both breadth-first searches, fast recovery (golem_search, Section
    4.2's Recover) and the complete lookahead (golem_lookahead, Section
    3's "the rest still terminates"), identify what they meet in the
    native store (cpp/src/native/search.cpp): a world up to
    interchangeable objects, or a configuration (a key for the program
    and the world).  This module is their one way into that table, and
    their one budget counter: a search ticks once for each thing it
    examines, and stops when the ticks pass its node budget.  Fast
    recovery also keeps its levels there (expanded_world/5 and after):
    the worlds it expanded, each with how it was reached, and the
    entries of a level, pairs of an expanded world and an action, a few
    bytes each instead of terms on Prolog's stacks.
*/
:- module(golem_search_table,
          [ with_search_table/4,      % +Kind, +Classes, -Table, :Goal
            search_depth/2,           % +Table, +Depth
            new_world/2,              % +Table, +NativeS
            new_configuration/3,      % +Table, +Key, +NativeS
            within_node_budget/2,     % +Table, +Nodes
            table_actions/3,          % +Table, +Domain, -Symmetric
            sweep/9,                  % +Table, +Memo, +NativeS, +Expanded, +Keep, +Limits, +From, +FromPossible, -Stop
            expanded_world/5,         % +Table, +NativeS, +Parent, +ActionNumber, -Expanded
            keep_entry/3,             % +Table, +Expanded, +Action
            start_level/2,            % +Table, -Count
            level_entry/5,            % +Table, +I, -Expanded, -ActionNumber, -Step
            expanded_plan/3           % +Table, +Expanded, -Actions
          ]).

:- meta_predicate with_search_table(+, +, -, 0).

%!  with_search_table(+Kind, +Classes, -Table, :Goal) is semidet.
%
%   Goal runs with a fresh Table whose worlds count objects of each of
%   Classes (lists of interchangeable atoms; [] for none) as one; the
%   table is gone afterwards, however Goal ends.  Kind (recovery or
%   lookahead) names the search in its progress reports.
with_search_table(Kind, Classes, Table, Goal) :-
    setup_call_cleanup(
        golem_native:golem_native_search_begin(Kind, Classes, Table),
        Goal,
        golem_native:golem_native_search_end(Table)).

%!  search_depth(+Table, +Depth) is det.
%
%   The search now tries plans of length Depth (for its progress reports).
search_depth(Table, Depth) :-
    golem_native:golem_native_search_depth(Table, Depth).

%!  new_world(+Table, +NativeS) is semidet.
%
%   The world of NativeS was not met before (and now has been).
new_world(Table, '$golem_sit'(Node)) :-
    golem_native:golem_native_search_visit(Table, Node, true).

%!  new_configuration(+Table, +Key, +NativeS) is semidet.
%
%   The pair of Key (text) and the world of NativeS was not met before.
new_configuration(Table, Key, '$golem_sit'(Node)) :-
    golem_native:golem_native_search_visit_keyed(Table, Node, Key, true).

%!  within_node_budget(+Table, +Nodes) is semidet.
%
%   Counts one more thing examined; fails when that makes more than
%   Nodes (0: no limit).
within_node_budget(Table, Nodes) :-
    golem_native:golem_native_search_tick(Table, Count),
    (   Nodes =:= 0
    ->  true
    ;   Count =< Nodes
    ).

%!  table_actions(+Table, +Domain, -Symmetric) is det.
%
%   Gives Table the domain's ground primitive actions, in declaration
%   order, so that it can filter them by symmetry (sweep/9):
%   Symmetric is true then, false when it cannot (no interchangeable
%   objects, or actions that are not ground).  The store keeps a domain's
%   actions for its later searches with the same classes.
table_actions(Table, Domain, Symmetric) :-
    (   golem_native:golem_native_search_cached_actions(Table, Domain)
    ->  Symmetric = true
    ;   findall(A, Domain:primitive_action(A), Actions),
        ground(Actions)
    ->  golem_native:golem_native_search_actions(Table, Domain, Actions),
        Symmetric = true
    ;   Symmetric = false
    ).

%!  sweep(+Table, +Memo, +NativeS, +Expanded, +Keep, +Limits, +From, +FromPossible, -Stop) is det.
%
%   Goes through the candidate actions of NativeS (expanded world
%   Expanded) from index From as golem_search's try_actions/10 would,
%   for as long as the memo of checks Memo answers: an action it knows
%   impossible is passed; a possible one counted against Limits
%   (limits(Nodes, Seconds, Start)), and when Memo fails the world it
%   leads to, kept for the next level (Keep = next_level) and passed.
%   Stop is done, nodes or seconds (a budget reached), possible(I, Rank,
%   Action) (Memo does not know whether candidate I, of rank Rank, is
%   possible: go on from I, with FromPossible = true if it is) or
%   check(I, Action) (candidate I is possible and counted: its world must
%   be tested).  FromPossible is true or unknown.
sweep(Table, Memo, '$golem_sit'(Node), Expanded, Keep, Limits, From, FromPossible, Stop) :-
    golem_native:golem_native_search_sweep(Table, Memo, Node, Expanded, Keep, Limits, From, FromPossible, Stop).

%!  expanded_world(+Table, +NativeS, +Parent, +ActionNumber, -Expanded) is det.
%
%   Notes NativeS as a world the search expanded, reached from expanded
%   world Parent (-1: NativeS is the root) by the action that
%   level_entry/5 numbered ActionNumber (0 for the root).  Expanded is
%   its number.
expanded_world(Table, '$golem_sit'(Node), Parent, ActionNumber, Expanded) :-
    golem_native:golem_native_search_expanded(Table, Node, Parent, ActionNumber, Expanded).

%!  keep_entry(+Table, +Expanded, +Action) is det.
%
%   The world Action leads to from expanded world Expanded is an entry of
%   the next level, after those kept before it.
keep_entry(Table, Expanded, Action) :-
    golem_native:golem_native_search_keep(Table, Expanded, Action).

%!  start_level(+Table, -Count) is det.
%
%   The entries kept since the last call make the current level; Count
%   is how many there are.
start_level(Table, Count) :-
    golem_native:golem_native_search_level(Table, Count).

%!  level_entry(+Table, +I, -Expanded, -ActionNumber, -Step) is det.
%
%   Entry I (from 0) of the current level: from expanded world Expanded,
%   Step = step(Action, NativeS) (Action done in the situation NativeS),
%   ActionNumber the action's number.
level_entry(Table, I, Expanded, ActionNumber, step(Action, '$golem_sit'(Node))) :-
    golem_native:golem_native_search_entry(Table, I, Expanded, Node, ActionNumber, Action).

%!  expanded_plan(+Table, +Expanded, -Actions) is det.
%
%   The actions from the root to expanded world Expanded, first first.
expanded_plan(Table, Expanded, Actions) :-
    golem_native:golem_native_search_plan(Table, Expanded, Actions).
