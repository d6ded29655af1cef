/*  golem_lookahead: does the rest of a program still terminate?

    Section 3: the cautious on-line interpreter commits to a step only
    when the rest of the program still has a terminating off-line
    execution, and Section 4.2's Relevant asks the same question after a
    disturbance.  The paper's listing asks it with its depth-first Do
    (lookahead reference).  This module answers it, and the cautious
    interpreter's step, in three ways that give the listing's answers:

    Witnesses (lookahead complete; reference is the listing as it is,
    searching at every step).  The listing's search that approves a step
    finds a whole
    terminating execution.  It is kept as a witness: when the next step
    starts from the configuration the witness continues from, and nothing
    in the rest of that execution bound a variable of it, the listing's
    search from there is the same search on the same term (a variant),
    so its step is the witness's next one.  The step is then taken
    without searching again.  A disturbance, or a configuration that is
    not the witness's, makes the next step search afresh.  The check of
    Relevant leaves a witness too (for the configuration it approves),
    and so does the fast recovery search's check of the world its plan
    leads to (for the plan followed by the program: plan_witness/6).

    Complete.  The listing's Do never returns on some programs that do
    terminate (star(a) : ?(C) where C needs two a's).  With lookahead
    complete, the listing's search runs alone for the context's budget of
    inferences.  When it has not answered by then, it starts again in a Prolog
    engine, side by side with a breadth-first search over configurations
    (program up to variable renaming, and world), each met once, in
    another engine.  The depth-first one gets sixteen steps for each
    breadth-first one (a step: one Trans step made).
    Whichever answers first is the answer: the listing's step with its
    witness, or the first step of the shortest terminating execution.
    Either search exhausting its space is a definite no.  The
    breadth-first search stops at the context's node budget, with an
    error that names it.

    Where a domain's clauses take situations apart
    (golem_situation_patterns), configurations are identified by their
    history rather than their world, since two histories to one world
    may differ to the domain.
*/
:- module(golem_lookahead,
          [ terminates/3,             % +Prog, +S, +Ctx
            terminates/4,             % +Prog, +S, -Witness, +Ctx
            cautious_step/7,          % +Prog, +S, +Witness0, -Prog1, -S1, -Witness, +Ctx
            plan_witness/6,           % +Prog1, +S1, +Prog, +Witness0, -Witness, +Ctx
            native_available/0,
            bounded_trans/5,          % +Prog, +S, -Prog1, -S1, +Ctx
            bounded_final/3,          % +Prog, +S, +Ctx
            native_context/4,         % +S, +Ctx, -NativeS, -NativeCtx
            configuration_key/4       % +Identify, +Prog, +S, -Key
          ]).

:- use_module(context).
:- use_module(evaluator).
:- use_module(transitions).
:- use_module(progression).
:- use_module(interpreters, [offline/4]).
:- use_module(situation_patterns, [history_dependent/1]).
:- use_module(search_table).
:- use_module(library(apply)).
:- use_module(library(lists)).

% ---------------------------------------------------------------------------
% One step, bounded

%!  bounded_trans(+Prog, +S, -Prog1, -S1, +Ctx) is nondet.
%!  bounded_final(+Prog, +S, +Ctx) is semidet.
%
%   Trans and Final as golem_transitions defines them, each solution
%   within the context's inference budget: a fluent, condition or
%   procedure of the domain that loops, or a pi whose test enumerates
%   without end, ends the search with a budget error instead of running
%   forever.  The searches and the on-line step call these; the paper's
%   own Do (offline/4, the reference lookahead) does not.
bounded_trans(Prog, S, Prog1, S1, Ctx) :-
    ctx_budget(Ctx, budget(_, _, Inferences)),
    call_with_inference_limit(trans(Prog, S, Prog1, S1, Ctx), Inferences, Result),
    within_step_budget(Result, Inferences).

bounded_final(Prog, S, Ctx) :-
    ctx_budget(Ctx, budget(_, _, Inferences)),
    call_with_inference_limit(final(Prog, S, Ctx), Inferences, Result),
    within_step_budget(Result, Inferences).

within_step_budget(Result, Inferences) :-
    (   Result == inference_limit_exceeded
    ->  format(string(Message),
               "one Trans or Final step of the program did not end within the inference budget of ~d (does a fluent, condition or procedure of the domain loop, or a pi test enumerate without end?)",
               [Inferences]),
        throw(error(golem_error(budget, Message), _))
    ;   true
    ).

% ---------------------------------------------------------------------------
% The questions

%!  terminates(+Prog, +S, +Ctx) is semidet.
%
%   Do(Prog, S, _) has a solution.  The complete check throws
%   error(golem_error(budget, Message), _) when its node budget runs out
%   before it has an answer.
terminates(Prog, S, Ctx) :-
    terminates(Prog, S, _, Ctx).

%!  terminates(+Prog, +S, -Witness, +Ctx) is semidet.
%
%   As terminates/3; Witness is the execution found, for cautious_step/7
%   from (Prog, S), or none.
terminates(Prog, S, Witness, Ctx) :-
    ctx_lookahead(Ctx, How),
    answer(How, exists(Prog, S), Witness, Ctx).

%!  cautious_step(+Prog, +S, +Witness0, -Prog1, -S1, -Witness, +Ctx) is semidet.
%
%   The step the cautious interpreter commits to from (Prog, S): the
%   listing's (the first Trans step whose rest terminates), or with the
%   complete lookahead, where the listing's search does not answer, the
%   first step of a shortest terminating execution.  Witness0 is a
%   witness from the previous step or check (or none), Witness the one
%   for (Prog1, S1).
cautious_step(Prog, S, Witness0, Prog1, S1, Witness, Ctx) :-
    ctx_lookahead(Ctx, How),
    (   How == complete,                  % reference: the listing, searching every time
        witness_step(Witness0, Prog, S, Prog1, S1, Witness)
    ->  true
    ;   answer(How, step(Prog, S), step(Prog1, S1, Witness), Ctx)
    ).

%   The witness's next step, when the witness is for (Prog, S) up to
%   variable renaming and what followed in it bound none of the
%   variables its program had when the search reached it (so that it is
%   still the term the search started from).
witness_step(witness(P, S, Vars, [step(P1, S1, Vars1)|Steps]), Prog, S0, P1, S1,
             witness(P1, S1, Vars1, Steps)) :-
    S == S0,
    distinct_variables(Vars),
    P =@= Prog,
    P = Prog.

distinct_variables(Vars) :-
    maplist(var, Vars),
    sort(Vars, Distinct),
    same_length(Vars, Distinct).

%!  plan_witness(+Prog1, +S1, +Prog, +Witness0, -Witness, +Ctx) is det.
%
%   Witness is a witness for (Prog1, S1), Prog1 a recovery plan followed
%   by Prog, made from Witness0, the one the recovery search's check of
%   the plan's world S2 left for (Prog, S2); none when that cannot be
%   told.  The listing's step from each configuration on the way is the
%   plan's next action, the first Trans step there (replayed), since the
%   rest terminates from there (the check); its situation is the one the
%   search made, S2's ancestor.  Once the plan is spent (Prog1 has become
%   F : Prog, F made of nil alone), Trans of F : Prog steps exactly as
%   Trans of Prog, so the check's execution goes on from there.
plan_witness(Prog1, S1, Prog, Witness0, Witness, Ctx) :-
    (   Witness0 = witness(P, S2, Vars, Steps2),
        P == Prog,
        distinct_variables(Vars),
        native_path(S1, S2, [], Path),
        plan_steps(Path, S1, Prog1, Prog, Steps, Steps2, Ctx)
    ->  term_variables(Prog1, Vars1),
        Witness = witness(Prog1, S1, Vars1, Steps)
    ;   Witness = none
    ).

%   Path: the native situations after S1 up to S2, oldest first, when S1
%   is one of S2's ancestors (the search's situations descend from its
%   root, S1 itself).
native_path('$golem_sit'(N1), '$golem_sit'(N), Path0, Path) :-
    (   N == N1
    ->  Path = Path0
    ;   golem_native:golem_native_parent(N, Parent, _),
        native_path('$golem_sit'(N1), '$golem_sit'(Parent), ['$golem_sit'(N)|Path0], Path)
    ).

%   The plan's steps along Path, ending where Prog's execution (Tail)
%   begins.
plan_steps([], _, Spent : Rest, Prog, Tail, Tail, _) :-
    Rest == Prog,
    spent(Spent).
plan_steps([S|Path], S0, P, Prog, [step(P1, S, Vars1)|Steps], Tail, Ctx) :-
    last_action(S, S0, A, Ctx),
    once(bounded_trans(P, S0, P1, Replayed, Ctx)),
    last_action(Replayed, S0, A, Ctx),   % the first step is the plan's action
    term_variables(P1, Vars1),
    plan_steps(Path, S, P1, Prog, Steps, Tail, Ctx).

%   A program of nil and sequences alone: final once, with no Trans step.
spent(P) :-
    (   P == nil
    ->  true
    ;   nonvar(P),
        P = (P1 : P2),
        spent(P1),
        spent(P2)
    ).

% ---------------------------------------------------------------------------
% The listing's search, recording the execution it finds

%!  execution(+Prog, +S, -Steps, +Tick, +Ctx) is nondet.
%
%   Do as offline/4 searches it, final first and then each Trans step in
%   order; Steps is the execution, a list of step(Prog1, S1, Vars1) with
%   Vars1 the variables of Prog1 when the search reached it.  Tick counts
%   the steps (see tick/1).
execution(Prog, S, Steps, Tick, Ctx) :-
    search_final(Tick, Prog, S, Ctx), Steps = []
    ;   search_trans(Tick, Prog, S, Prog1, S1, Ctx),
        tick(Tick),
        term_variables(Prog1, Vars1),
        Steps = [step(Prog1, S1, Vars1)|Rest],
        execution(Prog1, S1, Rest, Tick, Ctx).

%   A step of the listing's search.  Each is bounded (bounded_trans/5),
%   except within answer/4's limit on the whole search (Tick
%   within_limit): that limit, as large and started before, is always
%   reached first, so a step's own would only cost its setting up.
search_final(within_limit, Prog, S, Ctx) :- !,
    final(Prog, S, Ctx).
search_final(_, Prog, S, Ctx) :-
    bounded_final(Prog, S, Ctx).

search_trans(within_limit, Prog, S, Prog1, S1, Ctx) :- !,
    trans(Prog, S, Prog1, S1, Ctx).
search_trans(_, Prog, S, Prog1, S1, Ctx) :-
    bounded_trans(Prog, S, Prog1, S1, Ctx).

%   The listing's search for a question, and what it answers.
listing(exists(Prog, S), Tick, witness(Prog, S, Vars, Steps), Ctx) :-
    term_variables(Prog, Vars),
    once(execution(Prog, S, Steps, Tick, Ctx)).
listing(step(Prog, S), Tick, step(Prog1, S1, witness(Prog1, S1, Vars1, Steps)), Ctx) :-
    once(( search_trans(Tick, Prog, S, Prog1, S1, Ctx),
           tick(Tick),
           term_variables(Prog1, Vars1),
           execution(Prog1, S1, Steps, Tick, Ctx)
         )).

%!  answer(+How, +Question, -Answer, +Ctx) is semidet.
%
%   The reference is the listing as it is: Do, keeping nothing.
answer(reference, exists(Prog, S), none, Ctx) :-
    once(offline(Prog, S, _, Ctx)).
answer(reference, step(Prog, S), step(Prog1, S1, none), Ctx) :-
    once(( trans(Prog, S, Prog1, S1, Ctx),
           offline(Prog1, S1, _, Ctx)
         )).
answer(complete, Question, Answer, Ctx) :-
    ctx_budget(Ctx, budget(_, _, Inferences)),
    call_with_inference_limit(listing(Question, within_limit, Answer0, Ctx), Inferences, Result),
    (   Result == inference_limit_exceeded
    ->  side_by_side(Question, Answer, Ctx)
    ;   Answer = Answer0
    ).

% ---------------------------------------------------------------------------
% Both searches side by side

% Steps of the depth-first search per turn, and of the breadth-first one.
listing_slice(4096).
breadth_first_slice(256).

%   tick(+Tick): a step made.  none and within_limit (the listing's search
%   alone, on its own or under answer/4's limit) count nothing; a slice
%   yields to the other engine after Size steps.
tick(none).
tick(within_limit).
tick(slice(Counter, Size)) :-
    arg(1, Counter, N0),
    N is N0 + 1,
    (   N >= Size
    ->  nb_setarg(1, Counter, 0),
        engine_yield(tick)
    ;   nb_setarg(1, Counter, N)
    ).

%!  side_by_side(+Question, -Answer, +Ctx) is semidet.
%
%   The listing's search and the breadth-first one in turns, in engines
%   of their own; the first to answer answers.  In plain swipl (no native
%   store to identify worlds) only the listing's.
side_by_side(Question, Answer, Ctx) :-
    question_configuration(Question, Prog, S),
    (   native_available,
        native_context(S, Ctx, NS, NCtx)
    ->  listing_slice(ListingSlice),
        breadth_first_slice(BreadthSlice),
        ctx_budget(Ctx, budget(Nodes, _, _)),
        ctx_domain(Ctx, D),
        (   history_dependent(D)
        ->  Identify = history
        ;   Identify = world
        ),
        with_search_table(lookahead, [], Search,
            setup_call_cleanup(
                ( engine_create(Question-Answer0,
                                listing(Question, slice(ticks(0), ListingSlice), Answer0, Ctx),
                                Listing),
                  engine_create(First,
                                breadth_first(Prog, NS, Identify, Search, Nodes,
                                              slice(ticks(0), BreadthSlice), NCtx, First),
                                BreadthFirst)
                ),
                race(Listing, BreadthFirst, Winner),
                ( engine_destroy(Listing), engine_destroy(BreadthFirst) ))),
        winner_answer(Winner, Question, S, Ctx, Answer)
    ;   listing(Question, none, Answer, Ctx)
    ).

question_configuration(exists(Prog, S), Prog, S).
question_configuration(step(Prog, S), Prog, S).

%   Turns until one engine answers (listing(Question-Answer) or
%   breadth_first(First)) or fails (no terminating execution).  A
%   depth-first search that runs out of stack on a path without end
%   leaves the question to the breadth-first one, which is complete.
race(Listing, BreadthFirst, Winner) :-
    engine_next_reified(Listing, R1),
    (   R1 = the(tick)
    ->  engine_next_reified(BreadthFirst, R2),
        (   R2 = the(tick)
        ->  race(Listing, BreadthFirst, Winner)
        ;   outcome(R2, breadth_first, Winner)
        )
    ;   out_of_stack(R1)
    ->  alone(BreadthFirst, Winner)
    ;   outcome(R1, listing, Winner)
    ).

alone(BreadthFirst, Winner) :-
    engine_next_reified(BreadthFirst, R),
    (   R = the(tick)
    ->  alone(BreadthFirst, Winner)
    ;   outcome(R, breadth_first, Winner)
    ).

out_of_stack(exception(error(resource_error(_), _))).
out_of_stack(throw(error(resource_error(_), _))).

outcome(the(Answer), Who, Winner) :-
    Winner =.. [Who, Answer].
outcome(exception(E), _, _) :-                 % SWI-Prolog 9.0.4's form
    throw(E).
outcome(throw(E), _, _) :-                     % the documented one
    throw(E).
% no: the search exhausted its space; the race fails.

%   The listing's answer is a copy from its engine: unifying its question
%   with the caller's binds the program's variables as the listing's
%   search would have.
winner_answer(listing(Question-Answer), Question, _, _, Answer).
winner_answer(breadth_first(First), Question, S, Ctx, Answer) :-
    breadth_first_answer(Question, First, S, Ctx, Answer).

breadth_first_answer(exists(_, _), _, _, _, none).
breadth_first_answer(step(_, _), P1-NS1, S, Ctx, step(P1, S1, none)) :-
    (   ctx_evaluator(Ctx, golem_native)
    ->  S1 = NS1
    ;   NS1 = '$golem_sit'(N1),
        (   golem_native:golem_native_parent(N1, _, A)
        ->  successor(A, S, S1, Ctx)              % an action step
        ;   S1 = S
        )
    ).

%!  breadth_first(+Prog, +S, +Identify, +Search, +Nodes, +Tick, +Ctx, -First) is semidet.
%
%   Breadth-first over configurations, each once, in Trans order: First
%   is the first step (Prog1-S1) of the shortest terminating execution
%   from (Prog, S), or none when (Prog, S) is final.  Fails when the
%   configurations reachable are finite and none is final; throws a
%   budget error when there are more of them than Nodes.
breadth_first(Prog, S, Identify, Search, Nodes, Tick, Ctx, First) :-
    configurations([Prog-S-none], [], search(Identify, Search, Nodes, Tick), Ctx, First).

configurations([], [], _, _, _) :- !, fail.
configurations([], Next, Search, Ctx, First) :- !,
    reverse(Next, Level),
    configurations(Level, [], Search, Ctx, First).
configurations([P-S-First0|Rest], Next, Search, Ctx, First) :-
    (   bounded_final(P, S, Ctx)
    ->  First = First0
    ;   ctx_budget(Ctx, budget(_, _, Inferences)),
        call_with_inference_limit(findall(P1-S1, trans(P, S, P1, S1, Ctx), Steps), Inferences, Result),
        within_step_budget(Result, Inferences),
        Search = search(_, _, _, Tick),
        length(Steps, Made),
        ticks(Made, Tick),
        foldl(met_configuration(Search, First0), Steps, Next, Next1),
        configurations(Rest, Next1, Search, Ctx, First)
    ).

%   One tick for the configuration expanded and one for each step made.
ticks(Made, Tick) :-
    forall(between(0, Made, _), tick(Tick)).

met_configuration(search(Identify, Search, Nodes, _), First0, P-S, Next0, Next) :-
    configuration_key(Identify, P, S, Key),
    (   new_configuration(Search, Key, S)
    ->  (   First0 == none
        ->  First = P-S
        ;   First = First0
        ),
        Next = [P-S-First|Next0],
        budget_left(Search, Nodes)
    ;   Next = Next0
    ).

%!  configuration_key(+Identify, +Prog, +S, -Key) is det.
%
%   The program up to variable renaming (its variant hash), and for a
%   history-dependent domain (Identify history) the situation itself;
%   the store adds the world.
configuration_key(world, P, _, Key) :-
    variant_sha1(P, Key).
configuration_key(history, P, S, Key) :-
    variant_sha1(P, Hash),
    format(string(Key), "~w ~w", [Hash, S]).

budget_left(Search, Nodes) :-
    (   \+ within_node_budget(Search, Nodes)
    ->  format(string(Message),
               "the complete termination check stopped at its node budget of ~d configurations (the program's off-line search does not end within it)",
               [Nodes]),
        throw(error(golem_error(budget, Message), _))
    ;   true
    ).

% ---------------------------------------------------------------------------
% The native store, for searches that identify worlds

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
