/*  golem_check_memo_differential: the memo of failed checks against
    running the check.

    For seeded random histories of a domain (possible actions), asks of
    the world each one ends in whether the program terminates off-line
    from there, once by running the check and once through one memo of
    failed checks shared by all the worlds (as a recovery search shares
    one), in either order.  Reports the first world where the two
    answers differ, or how many worlds the memo answered without running
    the check.
*/
:- module(golem_check_memo_differential, [memo_differential/6]).

:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).

%!  memo_differential(+Domain, +ProgText, +FirstSeed, +Count, +MaxLength, -Report) is det.
%
%   Report is ok(Worlds, Answered, Failed): Worlds checked, Answered by
%   the memo alone, Failed checks among them; or mismatch(Seed, History,
%   Run, Remembered).
memo_differential(Domain, ProgText, First, Count, MaxLength, Report) :-
    golem_context:golem_context([domain(Domain), evaluator(native)], Ctx),
    golem_programs:read_program_text(ProgText, Domain, robot, Prog),
    findall(A, ( Domain:primitive_action(A), ground(A) ), Actions),
    Last is First + Count - 1,
    golem_check_memo:with_check_memo(Memo,
        golem_check_memo_differential:seeds(First, Last, MaxLength, Prog, Actions, Memo, Ctx, counts(0, 0, 0), Report)).

seeds(Seed, Last, _, _, _, _, _, counts(W, A, F), ok(W, A, F)) :-
    Seed > Last, !.
seeds(Seed, Last, MaxLength, Prog, Actions, Memo, Ctx, counts(W0, A0, F0), Report) :-
    set_random(seed(Seed)),
    random_between(0, MaxLength, Length),
    golem_evaluator:initial_situation(S0, Ctx),
    history(Length, Actions, Ctx, S0, S, [], History),
    S = '$golem_sit'(Node),
    (   golem_native:golem_native_memo_fails(Memo, Node) -> Answered = 1 ; Answered = 0 ),
    (   Seed mod 2 =:= 0
    ->  run(Prog, S, Ctx, Run),
        remembered(Memo, Prog, S, Ctx, Remembered)
    ;   remembered(Memo, Prog, S, Ctx, Remembered),
        run(Prog, S, Ctx, Run)
    ),
    (   Run == Remembered
    ->  W is W0 + 1,
        A is A0 + Answered,
        ( Run == false -> F is F0 + 1 ; F = F0 ),
        Next is Seed + 1,
        seeds(Next, Last, MaxLength, Prog, Actions, Memo, Ctx, counts(W, A, F), Report)
    ;   Report = mismatch(Seed, History, Run, Remembered)
    ).

run(Prog, S, Ctx, Outcome) :-
    (   golem_lookahead:terminates(Prog, S, Ctx) -> Outcome = true ; Outcome = false ).

remembered(Memo, Prog, S, Ctx, Outcome) :-
    (   golem_check_memo:remembered_check(Memo, S, golem_lookahead:terminates(Prog, S, Ctx))
    ->  Outcome = true
    ;   Outcome = false
    ).

history(0, _, _, S, S, H0, H) :- !,
    reverse(H0, H).
history(K, Actions, Ctx, S0, S, H0, H) :-
    include(possible_in(Ctx, S0), Actions, Possible),
    (   Possible == []
    ->  reverse(H0, H), S = S0
    ;   random_member(A, Possible),
        golem_evaluator:successor(A, S0, S1, Ctx),
        K1 is K - 1,
        history(K1, Actions, Ctx, S1, S, [A|H0], H)
    ).

possible_in(Ctx, S, A) :-
    once(golem_evaluator:possible(A, S, Ctx)).
