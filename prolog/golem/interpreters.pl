/*  golem_interpreters: Do and the on-line interpreters of Section 3.

    offline/4 is the paper's Do (Section 2.1, "Trans* and Do"): search
    for a terminating execution.  online/4 is the on-line interpreter:
    brave (commit to the first step Trans offers) or cautious (commit to
    the first step after which the rest still terminates off-line),
    according to the context's mode.  The cut in online/4 is the paper's
    point of commitment: a robot cannot undo what it has done.

    terminates/3 is the check "the rest still terminates off-line" that
    the cautious interpreter and the monitor make.  The paper's Do is
    depth-first and never returns on some programs that do terminate
    (star(a) : ?(C) where C needs two a's: it keeps taking another a).
    The complete check (lookahead complete) runs the listing's search
    first, and only when it has not answered within a bound of
    inferences, a breadth-first search over configurations (program,
    world), each once, which finds a terminating one whenever there is
    one.  Where the listing answers, its answer is kept, so the cautious
    interpreter commits to exactly the step the listing commits to.
*/
:- module(golem_interpreters,
          [ offline/4,                % +Prog, +S0, -Sf, +Ctx
            online/4,                 % +Prog, +S0, -Sf, +Ctx
            online_trans/5,           % +Prog, +S, -Prog1, -S1, +Ctx
            terminates/3,             % +Prog, +S, +Ctx
            native_available/0,
            native_context/4          % +S, +Ctx, -NativeS, -NativeCtx
          ]).

:- use_module(context).
:- use_module(evaluator).
:- use_module(transitions).
:- use_module(progression).
:- use_module(library(apply)).
:- use_module(library(lists)).

%!  offline(+Prog, +S0, -Sf, +Ctx) is nondet.
%
%   Do(Prog, S0, Sf): Sf is a terminating situation of Prog from S0.
offline(Prog, S0, Sf, Ctx) :-
    final(Prog, S0, Ctx), S0 = Sf
    ;   trans(Prog, S0, Prog1, S1, Ctx),
        offline(Prog1, S1, Sf, Ctx).

%!  online(+Prog, +S0, -Sf, +Ctx) is semidet.
%
%   On-line execution of Prog from S0 ends in Sf.  Brave mode may reach
%   a dead end although Prog has a terminating situation (footnote 10).
online(Prog, S0, Sf, Ctx) :-
    final(Prog, S0, Ctx), S0 = Sf
    ;   online_trans(Prog, S0, Prog1, S1, Ctx),   % select a first action
        !,                                        % commit to it
        online(Prog1, S1, Sf, Ctx).

%!  online_trans(+Prog, +S, -Prog1, -S1, +Ctx) is nondet.
%
%   The steps an on-line interpreter may commit to, in the order it
%   tries them: every Trans step (brave), or every Trans step whose rest
%   terminates off-line (cautious).
online_trans(Prog, S, Prog1, S1, Ctx) :-
    ctx_mode(Ctx, Mode),
    mode_trans(Mode, Prog, S, Prog1, S1, Ctx).

mode_trans(brave, Prog, S, Prog1, S1, Ctx) :-
    trans(Prog, S, Prog1, S1, Ctx).
mode_trans(cautious, Prog, S, Prog1, S1, Ctx) :-
    ctx_lookahead(Ctx, How),
    cautious_trans(How, Prog, S, Prog1, S1, Ctx).

%   The paper's cautious step: every Trans step whose rest terminates, in
%   order.  The complete one commits to the same first step when the
%   listing finds it within the inference budget; when it does not (a
%   depth-first search that never returns), to the first step of the
%   shortest terminating execution.
cautious_trans(reference, Prog, S, Prog1, S1, Ctx) :-
    trans(Prog, S, Prog1, S1, Ctx),
    offline(Prog1, S1, _, Ctx).                   % the rest terminates
cautious_trans(complete, Prog, S, Prog1, S1, Ctx) :-
    within_listing_budget(first_cautious_step(Prog, S, Step, Ctx), Ctx, Answered),
    (   Answered == true
    ->  true
    ;   shortest_completion(Prog, S, first(Step), Ctx)
    ),
    Step = Prog1-S1.

first_cautious_step(Prog, S, Prog1-S1, Ctx) :-
    once(cautious_trans(reference, Prog, S, Prog1, S1, Ctx)).

% ---------------------------------------------------------------------------
% Can a program still terminate?

%!  terminates(+Prog, +S, +Ctx) is semidet.
%
%   Do(Prog, S, _) has a solution: the paper's depth-first search (the
%   lookahead reference), or the complete check.  The complete check
%   throws error(golem_error(budget, Message), _) when its search budget
%   runs out before it has an answer.
terminates(Prog, S, Ctx) :-
    ctx_lookahead(Ctx, How),
    terminates(How, Prog, S, Ctx).

terminates(reference, Prog, S, Ctx) :-
    once(offline(Prog, S, _, Ctx)).
terminates(complete, Prog, S, Ctx) :-
    within_listing_budget(once(offline(Prog, S, _, Ctx)), Ctx, Answered),
    (   Answered == true
    ->  true
    ;   shortest_completion(Prog, S, exists, Ctx)
    ).

%!  within_listing_budget(:Goal, +Ctx, -Answered) is semidet.
%
%   Runs Goal (the listing's search) for at most the context's inference
%   budget: fails when Goal fails, Answered is true when it succeeds, and
%   unknown when the budget ran out first.
within_listing_budget(Goal, Ctx, Answered) :-
    ctx_budget(Ctx, budget(_, _, Inferences)),
    call_with_inference_limit(Goal, Inferences, Result),
    (   Result == inference_limit_exceeded
    ->  Answered = unknown
    ;   Answered = true
    ).

%!  shortest_completion(+Prog, +S, ?What, +Ctx) is semidet.
%
%   Breadth-first over configurations (program, world), each once, in
%   Trans order: succeeds when Prog has a terminating execution from S,
%   What being exists, or first(Prog1-S1) with the first step of the
%   shortest one.  Fails when the configurations reachable are finite and
%   none is final; throws a budget error when there are more of them than
%   the context's node budget allows.
shortest_completion(Prog, S, What, Ctx) :-
    (   native_available,
        native_context(S, Ctx, NS, NCtx)
    ->  ctx_budget(Ctx, budget(Nodes, _, _)),
        setup_call_cleanup(
            golem_native:golem_native_search_begin([], Search),
            configurations([Prog-NS-none], [], Nodes, Search, NCtx, First),
            golem_native:golem_native_search_end(Search)),
        native_step(First, S, Ctx, What)
    ;   once(offline(Prog, S, _, Ctx)),   % plain swipl: only the listing's search
        What = exists
    ).

%   The first step back in the monitor's own evaluator.
native_step(_, _, _, exists) :- !.
native_step(P1-NS1, S, Ctx, first(P1-S1)) :-
    (   ctx_evaluator(Ctx, golem_native)
    ->  S1 = NS1
    ;   NS1 = '$golem_sit'(N1),
        (   golem_native:golem_native_parent(N1, _, A)
        ->  successor(A, S, S1, Ctx)              % an action step
        ;   S1 = S
        )
    ).

configurations([], [], _, _, _, _) :- !, fail.
configurations([], Next, Nodes, Search, Ctx, First) :- !,
    reverse(Next, Level),
    configurations(Level, [], Nodes, Search, Ctx, First).
configurations([P-S-First0|Rest], Next, Nodes, Search, Ctx, First) :-
    (   final(P, S, Ctx)
    ->  First = First0
    ;   findall(P1-S1, trans(P, S, P1, S1, Ctx), Steps),
        foldl(new_configuration(Search, Nodes, First0), Steps, Next, Next1),
        configurations(Rest, Next1, Nodes, Search, Ctx, First)
    ).

new_configuration(Search, Nodes, First0, P-'$golem_sit'(N), Next0, Next) :-
    format(string(Key), "~q", [P]),
    golem_native:golem_native_search_visit_keyed(Search, N, Key, New),
    (   New == true
    ->  (   First0 == none
        ->  First = P-'$golem_sit'(N)
        ;   First = First0
        ),
        Next = [P-'$golem_sit'(N)-First|Next0],
        budget_left(Search, Nodes)
    ;   Next = Next0
    ).

budget_left(Search, Nodes) :-
    (   Nodes > 0,
        golem_native:golem_native_search_count(Search, Count),
        Count > Nodes
    ->  format(string(Message),
               "the complete termination check stopped at its node budget of ~d configurations (the program's off-line search does not end within it)",
               [Nodes]),
        throw(error(golem_error(budget, Message), _))
    ;   true
    ).

%!  native_available is semidet.
%
%   The native store is there (golem runs embedded, not in plain swipl).
native_available :-
    current_predicate(golem_native:golem_native_root/2).

%!  native_context(+S, +Ctx, -NS, -NCtx) is semidet.
%
%   NS is S as a native situation and NCtx a native context, for searches
%   that identify worlds; fails when the domain cannot be progressed.
native_context('$golem_sit'(N), Ctx, '$golem_sit'(N), Ctx) :- !.
native_context(S, Ctx, NS, NCtx) :-
    ctx_domain(Ctx, D),
    \+ progression_problem(D, _),
    ctx_with_evaluator(Ctx, golem_native, NCtx),
    situation_actions(S, Actions, Ctx),
    initial_situation(S0, NCtx),
    foldl(advance(NCtx), Actions, S0, NS).

advance(Ctx, A, S0, S) :-
    successor(A, S0, S, Ctx).
