/*  golem_explanation: why an exogenous program cannot have happened.

    The monitor performs an exogenous program with Do (Section 4.1).  When
    it has no execution in the current situation, the report it was built
    from contradicts the robot's model; the program is refused and the
    model kept.  This module says why, for the user: the first action of
    the program that is not possible where it would happen, and the first
    condition of its precondition axiom that fails there.
*/
:- module(golem_explanation,
          [ impossibility/4           % +Exo, +S, -Why, +Ctx
          ]).

:- use_module(context).
:- use_module(evaluator).
:- use_module(conditions, [is_fluent/2]).
:- use_module(constructs, [straight_line/2]).
:- use_module(library(lists)).

%!  impossibility(+Exo, +S, -Why, +Ctx) is det.
%
%   Why (a string) explains why Exo has no execution from S.
impossibility(Exo, S, Why, Ctx) :-
    (   straight_line(Exo, Actions)
    ->  first_impossible(Actions, S, Why, Ctx)
    ;   format(string(Why), "the exogenous program ~q has no execution in the current situation", [Exo])
    ).

first_impossible([], _, "the exogenous program has no execution in the current situation", _).
first_impossible([A|As], S, Why, Ctx) :-
    (   once(possible(A, S, Ctx))
    ->  successor(A, S, S1, Ctx),
        first_impossible(As, S1, Why, Ctx)
    ;   failed_precondition(A, S, Ctx, Failed)
    ->  format(string(Why), "~q is not possible: ~w", [A, Failed])
    ;   format(string(Why), "~q is not possible: no precondition axiom (poss/2) allows it", [A])
    ).

%   The first condition of a matching poss/2 clause that fails in S.
failed_precondition(A, S, Ctx, Failed) :-
    ctx_domain(Ctx, D),
    clause(D:poss(A, S), Body),
    first_failing(Body, S, D, Goal),
    !,
    describe(Goal, S, D, Failed).

first_failing((G1, G2), S, D, Goal) :- !,
    (   \+ call(D:G1)
    ->  Goal = G1
    ;   once(call(D:G1)),
        first_failing(G2, S, D, Goal)
    ).
first_failing(G, _, D, G) :-
    \+ call(D:G).

%   A fluent without its situation argument ("clear(o2) does not hold"),
%   a negated one ("ontable(r1) holds"), anything else as it stands.
describe(not(G), S, D, Text) :- !,
    describe(\+ G, S, D, Text).
describe(\+ G, S, D, Text) :- !,
    (   situation_free(G, S, D, Atom)
    ->  format(string(Text), "~q holds", [Atom])
    ;   format(string(Text), "~q holds", [G])
    ).
describe(G, S, D, Text) :-
    (   situation_free(G, S, D, Atom)
    ->  format(string(Text), "~q does not hold", [Atom])
    ;   format(string(Text), "~q fails", [G])
    ).

situation_free(G, S, D, Atom) :-
    compound(G),
    G =.. [F|Args],
    append(Front, [Last], Args),
    Last == S,
    Atom =.. [F|Front],
    is_fluent(D, Atom).
