/*  golem_bench: Prolog-side timing helpers of golem-bench.

    Timing loops run inside Prolog so that what is measured is the
    evaluator, not the C++ to Prolog call.
*/
:- module(golem_bench, [bench_history/4, bench_situation/4, bench_query/5, bench_recovery/7, bench_offline/4]).

:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(time)).

%!  bench_history(+Domain, +Seed, +Length, -Actions) is det.
%
%   A seeded random history of Length possible primitive actions (made
%   with the native evaluator, which is fast at any length).
bench_history(Domain, Seed, Length, Actions) :-
    golem_context:golem_context([domain(Domain), evaluator(native)], Ctx),
    golem_evaluator:initial_situation(S0, Ctx),
    findall(A, ( Domain:primitive_action(A), ground(A) ), All),
    set_random(seed(Seed)),
    walk(Length, All, S0, Ctx, Actions).

walk(0, _, _, _, []) :- !.
walk(K, All, S, Ctx, [A|As]) :-
    include(possible_in(Ctx, S), All, Possible),
    random_member(A, Possible),
    golem_evaluator:successor(A, S, S1, Ctx),
    K1 is K - 1,
    walk(K1, All, S1, Ctx, As).

possible_in(Ctx, S, A) :-
    once(golem_evaluator:possible(A, S, Ctx)).

%!  bench_situation(+Domain, +Evaluator, +Actions, -SituationAndContext) is det.
bench_situation(Domain, Evaluator, Actions, S-Ctx) :-
    golem_context:golem_context([domain(Domain), evaluator(Evaluator)], Ctx),
    golem_evaluator:initial_situation(S0, Ctx),
    foldl(advance(Ctx), Actions, S0, S).

advance(Ctx, A, S0, S) :-
    golem_evaluator:successor(A, S0, S, Ctx).

%!  bench_query(+Kind, +SituationAndContext, +Repetitions, -Seconds, -Answer) is det.
%
%   Times Repetitions evaluations of one fluent query: Kind ground asks
%   clear(r1); Kind enumerate lists every on(X, Y).
bench_query(ground, S-Ctx, Reps, Seconds, Answer) :-
    get_time(T0),
    forall(between(1, Reps, _), \+ \+ golem_conditions:holds(clear(r1), S, Ctx)),
    get_time(T1),
    Seconds is T1 - T0,
    (   golem_conditions:holds(clear(r1), S, Ctx) -> Answer = true ; Answer = false ).
bench_query(enumerate, S-Ctx, Reps, Seconds, Answer) :-
    get_time(T0),
    forall(between(1, Reps, _), findall(X-Y, golem_conditions:holds(on(X, Y), S, Ctx), _)),
    get_time(T1),
    Seconds is T1 - T0,
    findall(X-Y, golem_conditions:holds(on(X, Y), S, Ctx), Answer).

%!  bench_recovery(+Domain, +DisturbanceText, +ProgText, +How, +Bound, -Seconds, -Result) is det.
%
%   Times one recovery (golem_recovery:recover/5, recovery How) of Prog
%   from the world the Disturbance actions lead to from s0.  Result is the
%   plan, none, or timeout (more than 60 s: the reference is stopped by a
%   time limit, the fast search by its time budget).
bench_recovery(Domain, DisturbanceText, ProgText, How, Bound, Seconds, Result) :-
    term_string(Disturbance, DisturbanceText, [module(Domain)]),
    term_string(Prog, ProgText, [module(Domain)]),
    golem_context:golem_context([domain(Domain), evaluator(native), recovery(How), max_recovery(Bound),
                                 recovery_nodes(0), recovery_seconds(60)], Ctx),
    golem_evaluator:initial_situation(S0, Ctx),
    foldl(advance(Ctx), Disturbance, S0, S1),
    get_time(T0),
    catch(call_with_time_limit(60, golem_recovery:recover(Prog, S0, S1, R, Ctx)), time_limit_exceeded, R = timeout),
    get_time(T1),
    Seconds is T1 - T0,
    (   R = recovered(Plan, _, _)
    ->  Result = Plan
    ;   ( R == timeout ; R = none(budget(seconds, _)) )
    ->  Result = timeout
    ;   Result = none
    ).

%!  bench_offline(+Domain, +ProgText, +Evaluator, -Seconds) is det.
%
%   Times one off-line Do (offline/4, the listing's depth-first search)
%   of the program, from s0, to its first terminating situation.
bench_offline(Domain, Text, Evaluator, Seconds) :-
    golem_context:golem_context([domain(Domain), evaluator(Evaluator)], Ctx),
    golem_programs:read_program_text(Text, Domain, robot, Prog),
    golem_evaluator:initial_situation(S0, Ctx),
    get_time(T0),
    (   once(golem_interpreters:offline(Prog, S0, _, Ctx))
    ->  true
    ;   throw(error(bench(no_execution(Text)), _))
    ),
    get_time(T1),
    Seconds is T1 - T0.
