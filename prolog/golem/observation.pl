/*  golem_observation: fluents observed instead of actions (footnote 7).

    The paper's monitor assumes the robot observes every exogenous
    action.  Footnote 7 reconciles this with robots that sense only
    fluent values: one fictitious action per fluent alters that fluent's
    truth value, and the discrepancies between the sensed values and the
    robot's model are explained by the fictitious actions that must have
    "occurred".  Here the fictitious action is sensed(Atom, Value), for
    a ground primitive fluent atom and Value true or false.  It is always
    possible, it sets Atom to Value, and it leaves every other fluent as
    it was.

    A domain file knows nothing of sensed/2: when it is loaded, each
    clause of a primitive fluent is guarded so that it does not apply to
    a sensed action, and two clauses give the fictitious action's effect.
    For a Reiter-style successor-state axiom the guard changes nothing
    for the domain's own actions, and enumeration order is kept (the
    added clauses match only situations whose last action is sensed/2,
    where the guarded clauses do not apply).
*/
:- module(golem_observation,
          [ sensed_action/1,              % ?Action
            fluent_clause_expansion/3,    % +Clause, +Arity, -Clause1
            sensing_clauses/3,            % +Name, +Arity, -Clauses
            discrepancy_actions/5         % +S, +Sensed, +Observed, -Actions, +Ctx
          ]).

:- use_module(context).
:- use_module(conditions).
:- use_module(library(lists)).
:- use_module(library(apply)).

%!  sensed_action(?Action) is semidet.
%
%   Action is a fictitious action of footnote 7.
sensed_action(sensed(_, _)).

%!  fluent_clause_expansion(+Clause, +Arity, -Clause1) is det.
%
%   Clause1 is Clause (of a fluent predicate with Arity arguments, the
%   situation last) guarded against situations whose last action is a
%   fictitious one.  Clauses for s0, or for a named action, need no guard.
fluent_clause_expansion(Clause, Arity, Clause1) :-
    clause_parts(Clause, Head, Body),
    arg(Arity, Head, Situation),
    (   var(Situation)
    ->  Clause1 = (Head :- \+ Situation = do(sensed(_, _), _), Body)
    ;   Situation = do(Action, _), var(Action)
    ->  Clause1 = (Head :- \+ Action = sensed(_, _), Body)
    ;   Clause1 = Clause
    ).

clause_parts((Head :- Body), Head, Body) :- !.
clause_parts(Head, Head, true).


%!  sensing_clauses(+Name, +Arity, -Clauses) is det.
%
%   The effect of sensed/2 on fluent Name/Arity (situation last): a
%   sensed true atom holds, and every other atom keeps its value.
sensing_clauses(Name, Arity, [Effect, Persistence]) :-
    N is Arity - 1,
    length(Args, N),
    append(Args, [do(sensed(Atom, true), _)], EffectArgs),
    Atom =.. [Name|Args],
    Effect =.. [Name|EffectArgs],
    length(Args2, N),
    Atom2 =.. [Name|Args2],
    append(Args2, [do(sensed(Other, _), S)], PersistArgs),
    append(Args2, [S], PriorArgs),
    PersistHead =.. [Name|PersistArgs],
    Prior =.. [Name|PriorArgs],
    Persistence = (PersistHead :- Prior, Other \= Atom2).

%!  discrepancy_actions(+S, +Sensed, +Observed, -Actions, +Ctx) is det.
%
%   Actions are the fictitious actions that make the robot's model in S
%   agree with Sensed, a list of the ground atoms sensed true, on the
%   fluents in Observed (a list of Name/Arity, arities without the
%   situation).  For each observed fluent
%   in turn: first the atoms the model holds but were not sensed (set
%   false, in the model's order), then the sensed atoms the model does
%   not hold (set true, in standard order).
discrepancy_actions(S, Sensed, Observed, Actions, Ctx) :-
    foldl(fluent_discrepancies(S, Sensed, Ctx), Observed, Actions, []).

fluent_discrepancies(S, Sensed, Ctx, Name/Arity, Actions, Tail) :-
    functor(Pattern, Name, Arity),
    findall(Pattern, holds(Pattern, S, Ctx), Held0),
    list_to_set(Held0, Held),
    include(same_fluent(Name, Arity), Sensed, SensedHere0),
    sort(SensedHere0, SensedHere),
    exclude(member_of(SensedHere), Held, Falsified),
    exclude(member_of(Held), SensedHere, Verified),
    maplist(sensed_as(false), Falsified, Off),
    maplist(sensed_as(true), Verified, On),
    append(Off, On, Here),
    append(Here, Tail, Actions).

same_fluent(Name, Arity, Atom) :-
    functor(Atom, Name, Arity).

member_of(List, X) :-
    memberchk(X, List).

sensed_as(Value, Atom, sensed(Atom, Value)).
