/*  golem_recovery: Recover and straightLineProg of Section 4.2.

    Recover(Prog, S, S1, Prog1): Prog1 = p : Prog where p is a shortest
    straight-line program (a sequence of primitive actions) such that
    p : Prog terminates off-line from S1.  As the paper suggests, all
    plans of length 1 are tried, then of length 2, and so on up to the
    context's bound; within a length, actions are enumerated in the
    domain's declaration order, so the plan found is the first shortest
    one in that order.  Plans are generated action by action, each
    possible where it is done, and Do(p : Prog, S1, S2) is checked as
    Do(Prog, do(p, S1), S2): the same test, without generating
    sequences that could never be executed.
*/
:- module(golem_recovery,
          [ recover/5,                % +Prog, +S, +S1, -Result, +Ctx
            recover/6,                % +Prog, +S, +S1, -Result, -Witness, +Ctx
            plan_program/2            % +Actions, -Prog
          ]).

:- use_module(context).
:- use_module(library(time)).
:- use_module(evaluator).
:- use_module(interpreters).
:- use_module(lookahead).
:- use_module(search, [search_plan/6]).

%!  recover(+Prog, +S, +S1, -Result, +Ctx) is det.
%
%   Result is recovered(Plan, Prog1, Shortest): Plan is a list of
%   primitive actions after which Prog terminates off-line from S1 (the
%   first shortest one in declaration order, unless Shortest is false:
%   an undo plan), and Prog1 is Plan : Prog.  Otherwise Result is
%   none(Why): Why is bound(N) (no plan of at most N actions) or
%   budget(nodes|seconds, Limit) (the search stopped there).  The search
%   is the listing's (recovery reference) or golem_search's.
recover(Prog, S, S1, Result, Ctx) :-
    recover(Prog, S, S1, Result, _, Ctx).

%!  recover(+Prog, +S, +S1, -Result, -Witness, +Ctx) is det.
%
%   As recover/5; Witness is a witness (golem_lookahead) for the cautious
%   interpreter's next step from (Prog1, S1), made from the one the fast
%   search's check of the plan's world left, or none.
recover(Prog, S, S1, Result, Witness, Ctx) :-
    ctx_recovery(Ctx, How),
    (   How \== reference,
        search_plan(Prog, S1, exo(S, S1), Found, CheckWitness, Ctx),
        Found \== reference          % the fast search cannot run here
    ->  true
    ;   reference_plan(Prog, S1, Found, Ctx),
        CheckWitness = none
    ),
    recovery_result(Found, Prog, Result, Ctx),
    (   Result = recovered(_, Prog1, _)
    ->  plan_witness(Prog1, S1, Prog, CheckWitness, Witness, Ctx)
    ;   Witness = none
    ).

recovery_result(plan(Plan, Shortest), Prog, recovered(Plan, PlanProg : Prog, Shortest), _) :-
    plan_program(Plan, PlanProg).
recovery_result(none, _, none(bound(Bound)), Ctx) :-
    ctx_max_recovery(Ctx, Bound).
recovery_result(budget(Which, Limit), _, none(budget(Which, Limit)), _).

%!  reference_plan(+Prog, +S1, -Result, +Ctx) is det.
%
%   The paper's iterative deepening over action sequences.
%   It honours the node and time budgets as the fast search does: each
%   plan whose rest is tested counts, and the clock bounds the whole.
reference_plan(Prog, S1, Result, Ctx) :-
    ctx_budget(Ctx, budget(_, Seconds, _)),
    (   Seconds > 0
    ->  catch(call_with_time_limit(Seconds, reference_plan_within(Prog, S1, Result, Ctx)),
              time_limit_exceeded, Result = budget(seconds, Seconds))
    ;   reference_plan_within(Prog, S1, Result, Ctx)
    ).

reference_plan_within(Prog, S1, Result, Ctx) :-
    ctx_max_recovery(Ctx, Bound),
    ctx_budget(Ctx, budget(Nodes, Seconds, _)),
    get_time(Start),
    Tested = tested(0),
    (   once(( between(1, Bound, Length),
               length(Plan, Length),
               possible_actions(Plan, S1, S2, Ctx),
               (   reference_over_budget(Tested, Nodes, Seconds, Start, Over)
               ->  true
               ;   offline(Prog, S2, _, Ctx)
               )
             ))
    ->  (   nonvar(Over) -> Result = Over ; Result = plan(Plan, true) )
    ;   Result = none
    ).

reference_over_budget(Tested, Nodes, Seconds, Start, Over) :-
    arg(1, Tested, N0),
    N is N0 + 1,
    nb_setarg(1, Tested, N),
    (   Nodes > 0, N > Nodes
    ->  Over = budget(nodes, Nodes)
    ;   Seconds > 0, get_time(Now), Now - Start > Seconds
    ->  Over = budget(seconds, Seconds)
    ).

%!  possible_actions(?Actions, +S, -Sn, +Ctx) is nondet.
%
%   Actions is a list (of given length) of primitive actions, each
%   possible in the situation its predecessors lead to; Sn is where they
%   end.  Enumerated in declaration order, earliest action slowest.
possible_actions([], S, S, _).
possible_actions([A|As], S, Sn, Ctx) :-
    ctx_domain(Ctx, D),
    D:primitive_action(A),
    possible(A, S, Ctx),
    successor(A, S, S1, Ctx),
    possible_actions(As, S1, Sn, Ctx).

%!  plan_program(+Actions, -Prog) is det.
%
%   The straight-line program a1 : a2 : ... : an.
plan_program([A], A).
plan_program([A, B|As], A : P) :-
    plan_program([B|As], P).
