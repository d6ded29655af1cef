/*  golem_progression: can a domain's fluents be progressed?

    The native evaluator (golem_native) stores, at each situation, every
    true atom of each primitive fluent, found by asking the domain's
    successor-state axiom (Section 2: F(x, do(a, s)) == Phi_F(x, a, s),
    whose only situation term is s) with all of x unbound.  That gives
    the same answers, in the same order, as asking with x bound exactly
    when each clause is range-restricted: its only situation terms are
    s0 or do(A, S) in the head and S in the body; every variable a
    negation (\+ or not/1, \=, \==, arithmetic comparison) shares with the rest of
    the clause is bound before the negation is reached; and every head
    argument is bound at the end.  This module checks that, clause by
    clause, when a domain loads.  A domain that fails it still runs with
    the regression evaluator.
*/
:- module(golem_progression,
          [ progression_problem/2     % +Module, -Problem
          ]).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(situation_patterns, [situation_pattern_problem/2]).

%!  progression_problem(+Module, -Problem) is semidet.
%
%   Problem (a string) says which fluent's axiom cannot be progressed, or
%   which clause reads situations in a way native situations cannot
%   follow (golem_situation_patterns), and why; fails when the native
%   evaluator gives the domain's answers.
progression_problem(Module, Problem) :-
    (   fluent_problem(Module, Problem)
    ->  true
    ;   situation_pattern_problem(Module, Problem)
    ).

fluent_problem(Module, Problem) :-
    Module:fluent(Pattern),
    functor(Pattern, Name, Arity0),
    Arity is Arity0 + 1,
    functor(Head, Name, Arity),
    clause(Module:Head, Body, Ref),
    \+ golem_clause(Head, Arity),
    user_body(Body, UserBody),
    clause_problem(Module, Head, Arity, UserBody, Why),
    clause_place(Ref, Place),
    format(string(Problem), "fluent ~w/~d~w: ~w", [Name, Arity0, Place, Why]),
    !.

clause_place(Ref, Place) :-
    (   clause_property(Ref, line_count(Line))
    ->  format(string(Place), " (the clause at line ~d)", [Line])
    ;   Place = ""
    ).

% The clauses golem adds to every fluent (golem_native, golem_observation).
golem_clause(Head, Arity) :-
    arg(Arity, Head, Situation),
    nonvar(Situation),
    (   Situation = '$golem_sit'(_)
    ;   Situation = do(A, _), nonvar(A), A = sensed(_, _)
    ).

% The domain's own body, without golem's guard against sensed/2.
user_body((\+ _ = sensed(_, _), Body), Body) :- !.
user_body((\+ _ = do(sensed(_, _), _), Body), Body) :- !.
user_body(Body, Body).

%!  clause_problem(+Module, +Head, +Arity, +Body, -Why) is semidet.
clause_problem(Module, Head, Arity, Body, Why) :-
    arg(Arity, Head, Situation),
    (   var(Situation)
    ->  Why = "its situation argument is a variable; write an initial-situation clause for s0 and a successor-state axiom for do(A, S)"
    ;   Situation == s0
    ->  body_problem(Module, Head-Body, s0, Body, [], Bound, Why0),
        (   nonvar(Why0)
        ->  Why = Why0
        ;   unbound_head_problem(Head, Arity, Bound, Why)
        )
    ;   Situation = do(A, S), var(S)
    ->  term_variables(A-S, Given),
        body_problem(Module, Head-Body, S, Body, Given, Bound, Why0),
        (   nonvar(Why0)
        ->  Why = Why0
        ;   unbound_head_problem(Head, Arity, Bound, Why)
        )
    ;   format(string(Why), "its situation argument ~q is neither s0 nor do(A, S)", [Situation])
    ).

unbound_head_problem(Head, Arity, Bound, Why) :-
    Head =.. [_|Args],
    N is Arity - 1,
    length(Front, N),
    append(Front, [_], Args),
    term_variables(Front, Vars),
    member(V, Vars),
    \+ var_member(V, Bound),
    !,
    format(string(Why), "an argument (~p) can stay unbound, so the axiom can give atoms that are not ground", [V]).

%!  body_problem(+Module, +Clause, +S, +Goal, +Bound0, -Bound, -Why) is det.
%
%   Walks Goal left to right with Bound0 the variables bound before it
%   (a list, compared with ==); Bound those bound after.  Why is left unbound when
%   there is no problem.
body_problem(_, _, _, Goal, Bound, Bound, _) :-
    var(Goal),
    !.
body_problem(M, C, S, (A, B), Bound0, Bound, Why) :- !,
    body_problem(M, C, S, A, Bound0, Bound1, Why),
    (   var(Why)
    ->  body_problem(M, C, S, B, Bound1, Bound, Why)
    ;   Bound = Bound1
    ).
body_problem(M, C, S, (If -> Then ; Else), Bound0, Bound, Why) :- !,
    body_problem(M, C, S, (If, Then), Bound0, Bound1, Why),
    (   var(Why)
    ->  body_problem(M, C, S, Else, Bound0, Bound2, Why),
        var_intersection(Bound1, Bound2, Bound)
    ;   Bound = Bound1
    ).
body_problem(M, C, S, (A ; B), Bound0, Bound, Why) :- !,
    body_problem(M, C, S, A, Bound0, Bound1, Why),
    (   var(Why)
    ->  body_problem(M, C, S, B, Bound0, Bound2, Why),
        var_intersection(Bound1, Bound2, Bound)
    ;   Bound = Bound1
    ).
body_problem(M, C, S, (If -> Then), Bound0, Bound, Why) :- !,
    body_problem(M, C, S, (If, Then), Bound0, Bound, Why).
body_problem(_, C, _, Goal, _, Bound, _) :-
    ( Goal == fail ; Goal == false ),
    !,
    term_variables(C, Bound).       % nothing after it is ever reached
body_problem(M, C, S, Negation, Bound, Bound, Why) :-
    negation_as_failure(Negation, Inner),
    !,
    body_problem(M, C, S, Inner, Bound, _, Why),     % situations inside it
    (   var(Why)
    ->  negation_problem(C, Negation, Bound, Why)
    ;   true
    ).
body_problem(_, C, _, Goal, Bound, Bound, Why) :-
    negation(Goal),
    !,
    negation_problem(C, Goal, Bound, Why).
body_problem(_, _, _, X is E, Bound0, Bound, Why) :- !,
    (   unbound_in(E, Bound0, V)
    ->  format(string(Why), "~p is used in arithmetic (~p) before anything binds it", [V, X is E])
    ;   add_variables(X, Bound0, Bound)
    ).
body_problem(_, _, _, X = Y, Bound0, Bound, _) :- !,
    (   ( \+ unbound_in(X, Bound0, _) ; \+ unbound_in(Y, Bound0, _) )
    ->  add_variables(X-Y, Bound0, Bound)
    ;   Bound = Bound0
    ).
body_problem(M, _, S, Goal, Bound0, Bound, Why) :-
    (   fluent_call(M, Goal, Situation), Situation \== S
    ->  format(string(Why), "it asks ~p about the situation ~p, not about its predecessor", [Goal, Situation])
    ;   add_variables(Goal, Bound0, Bound)
    ).

%   not/1 is \+/1.
negation_as_failure(\+ Goal, Goal).
negation_as_failure(not(Goal), Goal).

negation(\+ _).
negation(not(_)).
negation(_ \= _).
negation(_ \== _).
negation(_ < _).
negation(_ > _).
negation(_ =< _).
negation(_ >= _).
negation(_ =:= _).
negation(_ =\= _).

%   A variable that a negation shares with the rest of the clause must be
%   bound when the negation is reached; one that occurs only inside it is
%   quantified there (A \= move(_, X): no move of anything onto X).
negation_problem(Clause, Goal, Bound, Why) :-
    term_variables(Goal, Vars),
    (   member(V, Vars),
        \+ var_member(V, Bound),
        occurrences(V, Clause, All),
        occurrences(V, Goal, Inside),
        All > Inside
    ->  format(string(Why), "~p is negated (in ~p) before anything binds it", [V, Goal])
    ;   true
    ).

occurrences(V, Term, N) :-
    term_variables_occurrences(Term, V, 0, N).

term_variables_occurrences(T, V, N0, N) :-
    (   var(T)
    ->  ( T == V -> N is N0 + 1 ; N = N0 )
    ;   compound(T)
    ->  T =.. [_|Args],
        foldl(occurrences_in(V), Args, N0, N)
    ;   N = N0
    ).

occurrences_in(V, T, N0, N) :-
    term_variables_occurrences(T, V, N0, N).

unbound_in(Term, Bound, V) :-
    term_variables(Term, Vars),
    member(V, Vars),
    \+ var_member(V, Bound),
    !.

% Sets of variables as lists, compared with == (the standard order of
% variables may change when Prolog collects garbage).
var_member(V, Vars) :-
    member(W, Vars), W == V, !.

add_variables(Term, Bound0, Bound) :-
    term_variables(Term, Vars),
    foldl(add_variable, Vars, Bound0, Bound).

add_variable(V, Bound0, Bound) :-
    (   var_member(V, Bound0)
    ->  Bound = Bound0
    ;   Bound = [V|Bound0]
    ).

var_intersection([], _, []).
var_intersection([V|Vs], B, C) :-
    (   var_member(V, B)
    ->  C = [V|C1]
    ;   C = C1
    ),
    var_intersection(Vs, B, C1).

fluent_call(M, Goal, Situation) :-
    callable(Goal),
    functor(Goal, Name, Arity),
    Arity > 0,
    Arity0 is Arity - 1,
    functor(Pattern, Name, Arity0),
    (   M:fluent(Pattern)
    ;   M:defined_fluent(Pattern)
    ),
    !,
    arg(Arity, Goal, Situation).
