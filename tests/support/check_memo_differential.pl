/*  golem_check_memo_differential: the memo of failed checks against
    running the check.

    For seeded random histories of a domain (possible actions), asks of
    the world each one ends in whether the program terminates off-line
    from there, once by running the check and once through one memo of
    failed checks shared by all the worlds (as a recovery search shares
    one), in either order; and, once the world before the last action
    has all its atoms computed, through the memo asked before the last
    situation is made (remembered_failure_after/3), which may only say
    that a check fails where running it fails and the memo asked of the
    made situation says so too.  Reports the first world
    where the answers differ, or how many worlds the memo answered
    without running the check, and how many before the situation was
    made.  And whether some of the domain's ground actions are possible
    there, once by running the precondition and once as the memo
    remembers it from other worlds (remembered_possible/4, as the search
    table's sweep asks it), which must agree where the memo knows.

    shared_memo_differential/7 does the same for two programs in turn,
    with the memos of two searches that share an action table, keyed by
    the table's ranks: the second starts with what the preconditions and
    axioms answered for the first, which must still agree with running
    them.
*/
:- module(golem_check_memo_differential, [memo_differential/6, shared_memo_differential/7]).

:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).

%!  memo_differential(+Domain, +ProgText, +FirstSeed, +Count, +MaxLength, -Report) is det.
%
%   Report is ok(Worlds, Answered, Failed, Unmade, Possible): Worlds
%   checked, Answered by the memo alone, Failed checks among them, Unmade
%   of them answered before their situation was made, Possible
%   preconditions the memo answered; or mismatch(Seed, History, Run,
%   Remembered) (Remembered is unmade_fails when the memo asked before
%   the situation was made said it fails), or possible_mismatch(Seed,
%   History, Action, Run, Remembered).
memo_differential(Domain, ProgText, First, Count, MaxLength, Report) :-
    findall(A, ( Domain:primitive_action(A), ground(A) ), Actions),
    Keyed = keyed(Actions, 1),
    golem_check_memo:with_check_memo(Memo, golem_check_memo_differential:differential(Domain, ProgText, First, Count, MaxLength, Keyed, Memo, Report)).

%!  shared_memo_differential(+Domain, +ProgTexts, +FirstSeed, +Count, +MaxLength, -Reports, -KnownAtStart) is det.
%
%   memo_differential/6 for each of the two ProgTexts in turn, each with
%   the memo of its own search of one search table (the domain's ground
%   actions, the first program's classes), keyed by the table's ranks.
%   Reports are the two reports; KnownAtStart is how many of the
%   domain's actions the second memo knew possible or not in s0 before
%   it had run anything (none without the table's shared answers).
shared_memo_differential(Domain, [Text1, Text2], First, Count, MaxLength, [Report1, Report2], KnownAtStart) :-
    golem_programs:read_program_text(Text1, Domain, robot, Prog1),
    golem_symmetry:program_classes(Domain, Prog1, Classes),
    findall(A, Domain:primitive_action(A), Actions),
    Keyed = keyed(Actions, 0),
    golem_search_table:with_search_table(recovery, Classes, Search,
        (   golem_search_table:table_actions(Search, Domain, true),
            golem_check_memo:with_search_check_memo(Search, Memo1,
                golem_check_memo_differential:differential(Domain, Text1, First, Count, MaxLength, Keyed, Memo1, Report1)),
            golem_check_memo:with_search_check_memo(Search, Memo2,
                (   golem_check_memo_differential:known_in_s0(Domain, Actions, Memo2, KnownAtStart),
                    golem_check_memo_differential:differential(Domain, Text2, First, Count, MaxLength, Keyed, Memo2, Report2)
                ))
        )).

known_in_s0(Domain, Actions, Memo, Known) :-
    golem_context:golem_context([domain(Domain), evaluator(native)], Ctx),
    golem_evaluator:initial_situation('$golem_sit'(Node), Ctx),
    aggregate_all(count,
                  ( nth0(Rank, Actions, _), golem_native:golem_native_memo_possible(Memo, Rank, Node, _) ),
                  Known).

%   Keyed is keyed(Actions, Base): an action is keyed by its place in
%   Actions, counted from Base.
differential(Domain, ProgText, First, Count, MaxLength, Keyed, Memo, Report) :-
    golem_context:golem_context([domain(Domain), evaluator(native)], Ctx),
    golem_programs:read_program_text(ProgText, Domain, robot, Prog),
    Last is First + Count - 1,
    seeds(First, Last, MaxLength, Prog, Keyed, Memo, Ctx, counts(0, 0, 0, 0, 0), Report).

seeds(Seed, Last, _, _, _, _, _, counts(W, A, F, U, P), ok(W, A, F, U, P)) :-
    Seed > Last, !.
seeds(Seed, Last, MaxLength, Prog, Keyed, Memo, Ctx, counts(W0, A0, F0, U0, P0), Report) :-
    Keyed = keyed(Actions, _),
    set_random(seed(Seed)),
    random_between(0, MaxLength, Length),
    golem_evaluator:initial_situation(S0, Ctx),
    history(Length, Actions, Ctx, S0, S, S0, Before, [], History),
    S = '$golem_sit'(Node),
    (   golem_native:golem_native_memo_fails(Memo, Node) -> Answered = 1 ; Answered = 0 ),
    (   Seed mod 3 =:= 0 -> Ranked = unranked ; Ranked = ranked(Keyed) ),
    unmade(History, Ranked, Memo, Before, Ctx, Unmade),
    (   Seed mod 2 =:= 0
    ->  run(Prog, S, Ctx, Run),
        remembered(Memo, Prog, S, Ctx, Remembered)
    ;   remembered(Memo, Prog, S, Ctx, Remembered),
        run(Prog, S, Ctx, Run)
    ),
    (   Run == Remembered,
        ( Unmade =:= 0 ; Run == false, Answered =:= 1 )
    ->  preconditions(Keyed, Memo, S, Ctx, P0, P, Mismatch),
        (   nonvar(Mismatch)
        ->  Mismatch = possible(Action, Ran, Known),
            Report = possible_mismatch(Seed, History, Action, Ran, Known)
        ;   W is W0 + 1,
            A is A0 + Answered,
            ( Run == false -> F is F0 + 1 ; F = F0 ),
            U is U0 + Unmade,
            Next is Seed + 1,
            seeds(Next, Last, MaxLength, Prog, Keyed, Memo, Ctx, counts(W, A, F, U, P), Report)
        )
    ;   Run == Remembered
    ->  Report = mismatch(Seed, History, Run, unmade_fails)
    ;   Report = mismatch(Seed, History, Run, Remembered)
    ).

%   For five of Keyed's actions at random (each keyed by its place, as
%   the search keys an action by its rank), whether it is possible in S:
%   as the memo knows it from earlier worlds, if it does, and by running
%   the precondition (remembered, for later worlds).  Counts the answers
%   known; Mismatch is possible(A, Ran, Known) at the first difference.
preconditions(Keyed, Memo, S, Ctx, P0, P, Mismatch) :-
    Keyed = keyed(Actions, Base),
    length(Actions, N),
    Top is N - 1 + Base,
    findall(I, ( between(1, 5, _), random_between(Base, Top, I) ), Picked),
    S = '$golem_sit'(Node),
    foldl(precondition(Keyed, Memo, S, Node, Ctx, Mismatch), Picked, P0, P).

precondition(keyed(Actions, Base), Memo, S, Node, Ctx, Mismatch, I, P0, P) :-
    Place is I - Base + 1,
    nth1(Place, Actions, A),
    (   once(golem_evaluator:possible(A, S, Ctx)) -> Ran = true ; Ran = false ),
    (   golem_native:golem_native_memo_possible(Memo, I, Node, Known)
    ->  P is P0 + 1,
        ( Known == Ran -> true ; var(Mismatch) -> Mismatch = possible(A, Ran, Known) ; true )
    ;   P = P0
    ),
    (   golem_check_memo:remembered_possible(Memo, I, S, golem_evaluator:possible(A, S, Ctx)) -> true ; true ).

%   Unmade is 1 when the memo, asked of the last action after every atom
%   of the world before it was computed, says the check fails.  Ranked
%   is unranked, or ranked(Keyed): the action is then keyed by its
%   place in Keyed, as the search keys it by its rank, and what its
%   axioms answer is remembered too (the probe trees).
unmade([], _, _, _, _, 0).
unmade([A|As], Ranked, Memo, Before, Ctx, Unmade) :-
    last([A|As], Last),
    golem_context:ctx_domain(Ctx, D),
    forall(D:fluent(P), findall(P, golem_evaluator:fluent_holds(P, Before, Ctx), _)),
    (   Ranked = ranked(keyed(Actions, Base))
    ->  once(nth1(Place, Actions, Last)),
        Rank is Place - 1 + Base
    ;   Rank = none
    ),
    Before = '$golem_sit'(Node),
    (   golem_native:golem_native_memo_fails_after(Memo, Node, Last, Rank) -> Unmade = 1 ; Unmade = 0 ).

run(Prog, S, Ctx, Outcome) :-
    (   golem_lookahead:terminates(Prog, S, Ctx) -> Outcome = true ; Outcome = false ).

remembered(Memo, Prog, S, Ctx, Outcome) :-
    (   golem_check_memo:remembered_check(Memo, S, golem_lookahead:terminates(Prog, S, Ctx))
    ->  Outcome = true
    ;   Outcome = false
    ).

%   Before is the situation before S's last action (S0 for none).
history(0, _, _, S, S, Before, Before, H0, H) :- !,
    reverse(H0, H).
history(K, Actions, Ctx, S0, S, Before0, Before, H0, H) :-
    include(possible_in(Ctx, S0), Actions, Possible),
    (   Possible == []
    ->  reverse(H0, H), S = S0, Before = Before0
    ;   random_member(A, Possible),
        golem_evaluator:successor(A, S0, S1, Ctx),
        K1 is K - 1,
        history(K1, Actions, Ctx, S1, S, S0, Before, [A|H0], H)
    ).

possible_in(Ctx, S, A) :-
    once(golem_evaluator:possible(A, S, Ctx)).
