/*  golem_evaluator: the one interface behind which fluents are evaluated.

    Section 2 of the paper: situations are histories do(A, S) built from
    s0, and a fluent is true in a situation as its successor-state axiom
    says.  Everything the semantics asks of situations goes through the
    predicates below, so that the evaluator (regression down the history,
    as in the paper, or another with the same meaning) can be swapped per
    context.  An evaluator is a module defining the same predicates, each
    with the context as last argument.
*/
:- module(golem_evaluator,
          [ initial_situation/2,      % -S0, +Ctx
            successor/4,              % +Action, +S, -S1, +Ctx
            possible/3,               % +Action, +S, +Ctx
            fluent_holds/3,           % +FluentAtom, +S, +Ctx
            last_action/4,            % +S1, +S, -Action, +Ctx
            situation_actions/3,      % +S, -Actions, +Ctx
            situation_term/3,         % +S, -DoTerm, +Ctx
            situation_recent/5        % +S, +Limit, -Recent, -Length, +Ctx
          ]).

:- use_module(context).
:- use_module(observation, [sensed_action/1]).
:- use_module(regression, []).
:- use_module(native, []).

%!  initial_situation(-S0, +Ctx) is det.
%
%   The situation the domain's initial-state clauses describe (S0).
initial_situation(S0, Ctx) :-
    ctx_evaluator(Ctx, E), E:initial_situation(S0, Ctx).

%!  successor(+Action, +S, -S1, +Ctx) is det.
%
%   S1 is do(Action, S).
successor(A, S, S1, Ctx) :-
    ctx_evaluator(Ctx, E), E:successor(A, S, S1, Ctx).

%!  possible(+Action, +S, +Ctx) is nondet.
%
%   Poss(Action, S) by the domain's precondition axioms, which read
%   either evaluator's situations (see golem_native).  The fictitious
%   actions of footnote 7 (golem_observation) are always possible.
possible(A, S, Ctx) :-
    (   sensed_action(A)
    ->  true
    ;   ctx_domain(Ctx, D),
        D:poss(A, S)
    ).

%!  fluent_holds(+Fluent, +S, +Ctx) is nondet.
%
%   Fluent (written without its situation argument, primitive or
%   defined) holds in S; enumerates bindings of its free arguments in
%   the order the domain's axioms produce them.
fluent_holds(F, S, Ctx) :-
    ctx_evaluator(Ctx, E), E:fluent_holds(F, S, Ctx).

%!  last_action(+S1, +S, -Action, +Ctx) is semidet.
%
%   S1 = do(Action, S); fails when S1 is S itself (a test step).
last_action(S1, S, A, Ctx) :-
    ctx_evaluator(Ctx, E), E:last_action(S1, S, A, Ctx).

%!  situation_actions(+S, -Actions, +Ctx) is det.
%
%   The actions of the history S, oldest first.
situation_actions(S, Actions, Ctx) :-
    ctx_evaluator(Ctx, E), E:situation_actions(S, Actions, Ctx).

%!  situation_recent(+S, +Limit, -Recent, -Length, +Ctx) is det.
%
%   Recent are the last Limit actions of the history S (all of them when
%   it has fewer), oldest first, and Length is how many it has.  A trace
%   of a long run prints only these at each step.
situation_recent(S, Limit, Recent, Length, Ctx) :-
    ctx_evaluator(Ctx, E), E:situation_recent(S, Limit, Recent, Length, Ctx).

%!  situation_term(+S, -Term, +Ctx) is det.
%
%   S as the paper prints it: s0 or do(A, S) terms.
situation_term(S, Term, Ctx) :-
    ctx_evaluator(Ctx, E), E:situation_term(S, Term, Ctx).
