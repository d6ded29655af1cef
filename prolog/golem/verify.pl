/*  golem_verify: the correctness properties of Section 6, checked
    exhaustively within stated bounds.

    Section 6 states what it means for a monitored program to be correct,
    for a postcondition P(s) and a condition Q(δ, s, s') (here a condition
    on s alone, default true):
      - weak:          whenever Monitor(δ, s, s', δ') gives δ', δ' has an
                       off-line execution from s' ending where P holds;
      - strong:        Monitor always gives such a δ';
      - even_stronger: as strong, and every terminating off-line execution
                       of δ' from s' ends where P holds;
      - system:        every monitored execution that terminates
                       (TransEM*(δ, s, nil, s')) ends where P holds.

    The quantifiers range over the configurations (δ, s) the closed loop
    reaches from the program and S0, and the disturbances s' the world may
    cause at each monitor call: none (noOp, s' = s), or an exogenous
    program of at most L declared exogenous actions, each possible where
    it happens, on runs with at most K such disturbances and at most N
    steps.  The loop is golem's own: the on-line interpreter's committed
    step (online_step/7) and the monitor (occurrence_outcome/6), so that a
    counterexample is a run `golem run --exo` reproduces.

    The search is explicit-state: a configuration is met once, identified
    by the program up to variable renaming and the world (the native
    store), and so is a monitor call, by its program, the world the
    disturbance leads to, whether anything happened and whether Q holds
    (the monitor's answer depends on nothing else).  Monitor calls are
    checked in order of disturbances, then steps, so that the first
    violation found is one with the fewest disturbances and, among those,
    the fewest steps.  The search needs the native store: in plain swipl
    verify/4 raises a usage error.

    Symmetry reduction is not applied: the monitor's recovery takes the
    first shortest plan in declaration order, which does not commute with
    swapping interchangeable objects, so the run from a swapped world is
    not the swapped run, and a reduced search would examine
    configurations no run reaches.
*/
:- module(golem_verify,
          [ verify/4,                 % +Prog, +Options, -Answer, +Ctx
            final_test/3,             % +Prog, +Domain, -Cond
            check_at_monitor_call/10  % +Property, +Post, +Pre, +Prog, +S, +Outcome, +Witness, -Verdict, +Nodes, +Ctx
          ]).

:- use_module(context).
:- use_module(evaluator).
:- use_module(conditions, [holds/3]).
:- use_module(transitions).
:- use_module(interpreters, [online_step/7]).
:- use_module(lookahead).
:- use_module(monitor, [occurrence_outcome/6, outcome_configuration/5]).
:- use_module(programs, [domain_action/3, sequence_program/2]).
:- use_module(situation_patterns, [history_dependent/1]).
:- use_module(search_table).
:- use_module(library(option)).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(ordsets)).
:- use_module(library(thread)).

%!  verify(+Prog, +Options, -Answer, +Ctx) is det.
%
%   Checks a property of Prog run from S0 under the monitor of Ctx (its
%   mode, recovery and budgets) within the bounds of Options:
%     - property(weak|strong|even_stronger|system)   (default strong)
%     - post(Cond)            P (required)
%     - pre(Cond)             Q, a condition on s (default true)
%     - disturbances(K)       most disturbances on a run (default 1)
%     - exo_length(L)         most actions in one exogenous program (default 1)
%     - exo_actions(Patterns) the exogenous actions tried: instances of
%                             these (default all: every declared one)
%     - max_steps(N)          most steps of a run (0: no limit; default 0)
%     - max_configurations(M) budget of configurations (0: none; default 1000000)
%     - seconds(T)            budget of seconds (0: none; default 0)
%     - threads(T)            threads examining configurations side by
%                             side (default 1); the answer is the same
%     - reuse_witnesses(B)    whether an execution the interpreter or the
%                             monitor found answers "has δ' an execution
%                             ending where P holds?" when it ends there
%                             (default true; false: always search, for
%                             testing that both agree)
%   Answer is one of
%     - holds(Stats)
%     - fails(Counterexample, Stats): Counterexample is
%       counterexample(Exos, Step, Did, Why): Exos are the exogenous
%       programs of the monitor calls up to the failing one, oldest first
%       (noOp where nothing happened), Step the number of the step after
%       which it fails, Did what the monitor did there (kept: nothing
%       happened; irrelevant; recovered(Plan); unrecoverable; terminated:
%       the run ended), and Why one of no_program(Reason)
%       (Monitor gave no δ'), no_execution (δ' has no execution ending
%       where P holds), bad_execution(Actions) (δ' has an execution,
%       these actions, ending where P does not hold) or bad_end (the run
%       terminated where P does not hold)
%     - unknown(Budget, Stats): Budget is configurations(M), seconds(T)
%       or check(Message) (a check of the monitor stopped at its budget)
%   Stats is a dict: configurations (distinct ones examined),
%   disturbances (distinct monitor calls with a disturbance examined),
%   worlds (distinct worlds of the configurations), the ends of runs met
%   (final, stuck, unrecoverable, cut at max_steps), and depth (the most
%   steps of a configuration examined).
verify(Prog, Options, Answer, Ctx) :-
    verify_spec(Options, Ctx, Spec),
    (   native_available, ctx_evaluator(Ctx, golem_native)
    ->  true
    ;   throw(error(golem_error(usage, "golem verify identifies worlds in the native store: it needs the native evaluator"), _))
    ),
    initial_situation(S0, Ctx),
    get_time(Start),
    Counts = stats{configurations: 0, disturbances: 0, worlds: 0, final: 0, stuck: 0, unrecoverable: 0, cut: 0,
                   depth: 0},
    with_search_table(verify, [], Table,
        setup_call_cleanup(
            true,
            ( Search = search(Spec, Table, Counts, Start),
              pend(Search, [state(0, 0, Prog, S0, none, [])], [], Classes),
              explore(Classes, Search, Answer0, Ctx) ),
            drop_pending(Table))),
    duplicate_term(Counts, Stats),
    answer_with(Answer0, Stats, Answer).

answer_with(holds, Stats, holds(Stats)).
answer_with(fails(Counterexample), Stats, fails(Counterexample, Stats)).
answer_with(unknown(Budget), Stats, unknown(Budget, Stats)).

%   The options, checked, and how configurations and monitor calls are
%   identified: by world, or for a domain whose clauses take situations
%   apart by history (golem_situation_patterns); a monitor call by its
%   outcome's inputs, which include the situation before the disturbance
%   only for undo-first recovery (golem_search).
verify_spec(Options, Ctx, Spec) :-
    option(property(Property), Options, strong),
    must_be(oneof([weak, strong, even_stronger, system]), Property),
    option(post(Post), Options),
    option(pre(Pre), Options, true),
    option(disturbances(K), Options, 1),
    must_be(nonneg, K),
    option(exo_length(L), Options, 1),
    must_be(nonneg, L),
    option(exo_actions(Patterns), Options, all),
    option(max_steps(MaxSteps), Options, 0),
    must_be(nonneg, MaxSteps),
    option(max_configurations(MaxConfigurations), Options, 1000000),
    must_be(nonneg, MaxConfigurations),
    option(seconds(Seconds), Options, 0),
    must_be(number, Seconds),
    option(threads(Threads), Options, 1),
    must_be(positive_integer, Threads),
    option(reuse_witnesses(Reuse), Options, true),
    must_be(boolean, Reuse),
    ctx_domain(Ctx, Domain),
    (   history_dependent(Domain) -> Identify = history ; Identify = world ),
    (   ctx_recovery(Ctx, undo_first) -> CallsBy = history ; CallsBy = Identify ),
    exogenous_actions(Domain, Patterns, Actions),
    Spec = spec{property: Property, post: Post, pre: Pre, disturbances: K, exo_length: L, actions: Actions,
                max_steps: MaxSteps, max_configurations: MaxConfigurations, seconds: Seconds, threads: Threads,
                identify: Identify, calls_by: CallsBy, reuse_witnesses: Reuse}.

%   The ground exogenous actions tried, in declaration order, each once.
exogenous_actions(Domain, Patterns, Actions) :-
    findall(A, ( domain_action(Domain, exogenous, A), ground(A), tried(Patterns, A) ), Actions0),
    list_to_set(Actions0, Actions).

tried(all, _).
tried(Patterns, A) :-
    is_list(Patterns),
    memberchk_subsumed(Patterns, A).

memberchk_subsumed([Pattern|Patterns], A) :-
    (   subsumes_term(Pattern, A) -> true ; memberchk_subsumed(Patterns, A) ).

%   The counts (a dict, see verify/4) go up by one, or to a new depth;
%   they are kept across the search's recursion (nb_set_dict/3).
count(Counts, Which) :-
    get_dict(Which, Counts, N0),
    N is N0 + 1,
    nb_set_dict(Which, Counts, N).

deepest(Counts, Depth) :-
    (   Depth > Counts.depth -> nb_set_dict(depth, Counts, Depth) ; true ).

% ---------------------------------------------------------------------------
% The closed loop, in order of disturbances and steps

%   What is still to be examined waits in classes, one per (disturbances,
%   steps), taken in that order; within a class, first made first.  An
%   item is one of
%     - state(K, Depth, Prog, S, Witness, Exos): a configuration reached
%       with K disturbances after Depth steps, Exos the exogenous programs
%       of its monitor calls, newest first;
%     - call(K, Depth, Prog, S, Witness, Exo, Actions, Exos): the monitor
%       call after step Depth that left (Prog, S), the world doing Exo
%       (noOp, or the K-th disturbance: Actions, each possible where it
%       happens);
%     - disturbances(K, Depth, Prog, S, Witness, Exos): the monitor calls
%       there with each possible K-th disturbance, made when their class
%       comes (taken/4; so that what waits is not every disturbance of
%       every configuration with fewer).
%   A monitor call is checked when its class comes, not when the step
%   before it is taken, so that every call with fewer disturbances, and
%   every call with as many after fewer steps, is checked before it: the
%   first that fails is a shortest counterexample.
%
%   The items of a class are taken together, as a batch.  The main thread
%   keeps the table of what was met (configurations, monitor calls and
%   worlds, in the native store): it drops what was met before, in
%   order, and counts the rest against the budget.  The rest are
%   examined side by side (threads), each on its own (Trans, the monitor,
%   the property's check), and their answers are taken in order: the
%   first that settles the question settles it, as it would one by one.
%
%   Waiting items are kept in the recorded database, outside Prolog's
%   stacks: they may be many, and the garbage collector would otherwise
%   go over all of them again and again.
explore([], _, holds, _).
explore([Class|Classes0], Search, Answer, Ctx) :-
    taken(Search, Class, Batch, Ctx),
    chunk_size(Search, Size),
    chunks(Batch, Size, Chunks),
    explore_chunks(Chunks, Search, Classes0, Classes, Answer0, Ctx),
    (   var(Answer0)
    ->  explore(Classes, Search, Answer, Ctx)
    ;   Answer = Answer0
    ).

%   A batch is examined a chunk at a time, so that the clock is read
%   often enough for --seconds; in order, as one batch would be.
explore_chunks([], _, Classes, Classes, _, _).
explore_chunks([Chunk|Chunks], Search, Classes0, Classes, Answer, Ctx) :-
    Search = search(Spec, _, _, _),
    (   over_time(Search)
    ->  Answer = unknown(seconds(Spec.seconds))
    ;   once(new_items(Chunk, Search, New, Exhausted, Ctx)),
        examine_all(New, Spec, Results, Ctx),
        settle(Results, Search, Settled),
        (   nonvar(Settled)
        ->  Answer = Settled
        ;   nonvar(Exhausted)
        ->  Answer = Exhausted
        ;   foldl(result_items, Results, Made, []),
            pend(Search, Made, Classes0, Classes1),
            explore_chunks(Chunks, Search, Classes1, Classes, Answer, Ctx)
        )
    ).

%   About a second of work on the paper's domain: the clock is read often
%   enough, and a chunk is worth handing to threads.  The same for any
%   number of threads, so that a search that fails has counted the same
%   configurations whatever the number of threads.
chunk_size(_, 2048).

%!  chunks(+List, +Size, -Chunks) is det.
%
%   List cut into Chunks of Size elements, the last one shorter.
chunks([], _, []).
chunks([X|Xs], Size, [Chunk|Chunks]) :-
    first_elements(Size, [X|Xs], Chunk, Rest),
    chunks(Rest, Size, Chunks).

first_elements(N, List, First, Rest) :-
    (   N =:= 0
    ->  First = [], Rest = List
    ;   List = []
    ->  First = [], Rest = []
    ;   List = [X|Xs],
        First = [X|First1],
        N1 is N - 1,
        first_elements(N1, Xs, First1, Rest)
    ).

result_items(result(_, Items, _), Made0, Made) :-
    append(Items, Made, Made0).

%   Items wait in their classes; Classes (an ordered set of K-Depth) gains
%   theirs.
pend(Search, Items, Classes0, Classes) :-
    foldl(pend_item(Search), Items, Classes0, Classes).

pend_item(search(_, Table, _, _), Item, Classes0, Classes) :-
    arg(1, Item, K),
    arg(2, Item, Depth),
    class_key(Table, K-Depth, Key),
    recordz(Key, Item),
    ord_add_element(Classes0, K-Depth, Classes).

%   The items of a class, in the order they were made, no longer
%   waiting; the disturbances of a monitor call made into its calls.
taken(search(Spec, Table, _, _), Class, Items, Ctx) :-
    class_key(Table, Class, Key),
    findall(Item, recorded(Key, Item), Items0),
    forall(recorded(Key, _, Ref), erase(Ref)),
    foldl(disturbed_calls(Spec, Ctx), Items0, Items, []).

disturbed_calls(Spec, Ctx, Item, Items0, Items) :-
    (   Item = disturbances(K, Depth, Prog, S, Witness, Exos)
    ->  findall(call(K, Depth, Prog, S, Witness, Exo, Actions, Exos),
                disturbance(Spec, S, Exo, Actions, Ctx),
                Calls),
        append(Calls, Items, Items0)
    ;   Items0 = [Item|Items]
    ).

class_key(Table, K-Depth, Key) :-
    format(atom(Key), "golem_verify ~w ~d ~d", [Table, K, Depth]).

%   However the search ends, nothing of it waits on.
drop_pending(Table) :-
    format(atom(Prefix), "golem_verify ~w ", [Table]),
    forall(( current_key(Key), atom(Key), sub_atom(Key, 0, _, _, Prefix), recorded(Key, _, Ref) ),
           erase(Ref)).

over_time(search(Spec, _, _, Start)) :-
    Spec.seconds > 0,
    get_time(Now),
    Now - Start > Spec.seconds.

%   The items of a batch not met before, in order, ready to examine (a
%   monitor call with the situation its disturbance leads to), counted;
%   a configuration also counts its world and its steps.  The budget of
%   configurations stops the batch at the configuration that would pass
%   it: Exhausted is then unknown(configurations(Max)).
new_items([], _, [], _, _).
new_items([Item|Items], Search, New, Exhausted, Ctx) :-
    Search = search(Spec, Table, Counts, _),
    (   Item = state(K, Depth, Prog, S, _, _)
    ->  item_key(Spec.identify, Spec.max_steps, K, state, Prog, S, Key),
        (   \+ new_configuration(Table, Key, S)
        ->  new_items(Items, Search, New, Exhausted, Ctx)
        ;   Max = Spec.max_configurations,
            Examined = Counts.configurations,
            Max > 0, Examined >= Max
        ->  New = [],
            Exhausted = unknown(configurations(Max))
        ;   count(Counts, configurations),
            deepest(Counts, Depth),
            search_depth(Table, Counts.depth),           % for progress reports: the longest run so far,
            within_node_budget(Table, 0),                % and a tick
            (   new_world(Table, S) -> count(Counts, worlds) ; true ),
            New = [Item|New1],
            new_items(Items, Search, New1, Exhausted, Ctx)
        )
    ;   Item = call(K, Depth, Prog, S, Witness, Exo, Actions, Exos),
        foldl(successor_in(Ctx), Actions, S, S1),
        item_key(Spec.calls_by, Spec.max_steps, K, call(Exo, Spec.pre, S, Ctx), Prog, S1, Key),
        (   new_configuration(Table, Key, S1)
        ->  (   Exo == noOp -> true ; count(Counts, disturbances) ),
            within_node_budget(Table, 0),                % a tick, for progress reports
            New = [call(K, Depth, Prog, S, Witness, Exo, S1, Exos)|New1]
        ;   New = New1
        ),
        new_items(Items, Search, New1, Exhausted, Ctx)
    ).

successor_in(Ctx, A, S, S1) :-
    successor(A, S, S1, Ctx).

%   What identifies an item: the program up to variable renaming and the
%   world (or history); for a monitor call, also whether anything
%   happened and whether Q holds before it; and the disturbances so far
%   when runs are cut at a number of steps (a configuration met again
%   with fewer disturbances has more steps left only then).
item_key(Identify, MaxSteps, K, What, Prog, S, Key) :-
    configuration_key(Identify, Prog, S, Key0),
    what_key(What, WhatKey),
    (   MaxSteps > 0
    ->  format(string(Key), "~w ~w ~d", [Key0, WhatKey, K])
    ;   format(string(Key), "~w ~w", [Key0, WhatKey])
    ).

what_key(state, state).
what_key(call(Exo, Pre, S, Ctx), Key) :-
    (   Exo == noOp -> Happened = none ; Happened = occurred ),
    (   holds_once(Pre, S, Ctx) -> Checked = checked ; Checked = unchecked ),
    format(string(Key), "call ~w ~w", [Happened, Checked]).

%   The results in order; the first that settles the question, if any.
settle([], _, _).
settle([result(Answer, _, Ends)|Results], Search, Settled) :-
    Search = search(_, _, Counts, _),
    maplist(count(Counts), Ends),
    (   Answer == next
    ->  settle(Results, Search, Settled)
    ;   Settled = Answer
    ).

%   Each item examined, in one thread or, for a batch of several, dealt
%   round the threads (one goal per thread: its items are copied to it,
%   and their results back, once), the results in the items' order.
examine_all(Items, Spec, Results, Ctx) :-
    length(Items, N),
    Threads is min(Spec.threads, N),
    (   Threads > 1
    ->  numlist(1, N, Numbers),
        pairs_keys_values(Numbered, Numbers, Items),
        numlist(1, Threads, Hands),
        maplist(hand_goal(Numbered, Threads, Spec, Ctx), Hands, HandResults, Goals),
        concurrent(Threads, Goals, []),
        append(HandResults, NumberedResults0),
        keysort(NumberedResults0, NumberedResults),
        pairs_values(NumberedResults, Results)
    ;   maplist(examine_caught(Spec, Ctx), Items, Results)
    ).

%   The goal of thread Hand: the items numbered Hand, Hand + Threads, ...
hand_goal(Numbered, Threads, Spec, Ctx, Hand, Results, maplist(examine_numbered(Spec, Ctx), Mine, Results)) :-
    include(dealt_to(Hand, Threads), Numbered, Mine).

dealt_to(Hand, Threads, I-_) :-
    (I - Hand) mod Threads =:= 0.

examine_numbered(Spec, Ctx, I-Item, I-Result) :-
    examine_caught(Spec, Ctx, Item, Result).

%!  examine_caught(+Spec, +Ctx, +Item, -Result) is det.
%
%   Result is result(Answer, Items, Ends): Answer is next, fails(...) or
%   unknown(...); Items are what follows the item (when next); Ends are
%   the ends of runs it met, to count.
examine_caught(Spec, Ctx, Item, Result) :-
    catch(once(examine(Item, Spec, Result, Ctx)),     % the domain's clauses may leave choice points
          error(golem_error(budget, Message), _),
          Result = result(unknown(check(Message)), [], [])).

examine(state(K, Depth, Prog, S, Witness, Exos), Spec, Result, Ctx) :-
    (   bounded_final(Prog, S, Ctx)
    ->  (   Spec.property == system,
            \+ holds_once(Spec.post, S, Ctx)
        ->  reverse(Exos, Calls),
            Result = result(fails(counterexample(Calls, Depth, terminated, bad_end)), [], [final])
        ;   Result = result(next, [], [final])
        )
    ;   Spec.max_steps > 0, Depth >= Spec.max_steps
    ->  Result = result(next, [], [cut])
    ;   online_step(Prog, S, Witness, Prog1, S1, Witness1, Ctx)
    ->  Depth1 is Depth + 1,
        (   K < Spec.disturbances
        ->  K1 is K + 1,
            Next = [call(K, Depth1, Prog1, S1, Witness1, noOp, [], Exos),
                    disturbances(K1, Depth1, Prog1, S1, Witness1, Exos)]
        ;   Next = [call(K, Depth1, Prog1, S1, Witness1, noOp, [], Exos)]
        ),
        Result = result(next, Next, [])
    ;   Result = result(next, [], [stuck])
    ).
examine(call(K, Depth, Prog, S, Witness, Exo, S1, Exos), Spec, Result, Ctx) :-
    (   Exo == noOp -> Occurrence = none ; Occurrence = occurred(S1) ),
    occurrence_outcome(Occurrence, Prog, S, Outcome, Witness0, Ctx),
    (   Outcome == no_exogenous -> Witness1 = Witness ; Witness1 = Witness0 ),
    ctx_budget(Ctx, budget(Nodes, _, _)),
    (   Spec.reuse_witnesses == true -> Known = Witness1 ; Known = none ),
    check_at_monitor_call(Spec.property, Spec.post, Spec.pre, Prog, S, Outcome, Known, Verdict, Nodes, Ctx),
    (   Verdict \== holds
    ->  reverse([Exo|Exos], Calls),
        monitor_did(Outcome, Did),
        verdict_result(Verdict, Calls, Depth, Did, Answer),
        Result = result(Answer, [], [])
    ;   outcome_configuration(Outcome, Prog, S, Prog1, S2)
    ->  Result = result(next, [state(K, Depth, Prog1, S2, Witness1, [Exo|Exos])], [])
    ;   Result = result(next, [], [unrecoverable])
    ).


%!  disturbance(+Spec, +S, -Exo, -Actions, +Ctx) is nondet.
%
%   What the world may do at a monitor call in S as a disturbance: an
%   exogenous program Exo of 1 to L Actions, shortest first, each in
%   declaration order and possible where it happens.
disturbance(Spec, S, Exo, Actions, Ctx) :-
    between(1, Spec.exo_length, Length),
    length(Actions, Length),
    possible_sequence(Actions, Spec.actions, S, Ctx),
    sequence_program(Actions, Exo).

possible_sequence([], _, _, _).
possible_sequence([A|As], Actions, S, Ctx) :-
    member(A, Actions),
    possible(A, S, Ctx),
    (   As == []
    ->  true
    ;   successor(A, S, S1, Ctx),
        possible_sequence(As, Actions, S1, Ctx)
    ).

verdict_result(unknown(Message), _, _, _, unknown(check(Message))).
verdict_result(fails(Why), Calls, Depth, Did, fails(counterexample(Calls, Depth, Did, Why))).

%   What the monitor did, for a counterexample's explanation.
monitor_did(no_exogenous, kept).
monitor_did(irrelevant(_), irrelevant).
monitor_did(recovered(_, Plan, _, _), recovered(Plan)).
monitor_did(unrecoverable(_, _), unrecoverable).
monitor_did(impossible(_), kept).

% ---------------------------------------------------------------------------
% Section 6's properties at one monitor call

%!  check_at_monitor_call(+Property, +Post, +Pre, +Prog, +S, +Outcome, +Witness, -Verdict, +Nodes, +Ctx) is det.
%
%   Whether the monitor call that gave Outcome (monitor_exogenous/6) for
%   Prog after the step that left S has the Property, with P = Post and
%   Q(δ, s, s') = Pre holding in s.  Witness is an off-line execution the
%   interpreter or the monitor found for the configuration execution
%   resumes in (golem_lookahead), or none.  Verdict is holds, fails(Why)
%   (see verify/4) or unknown(Message), when the check of every execution
%   of δ' stops at Nodes configurations.  The system property is a
%   property of runs, not of monitor calls: it holds at each of them.
check_at_monitor_call(system, _, _, _, _, _, _, holds, _, _) :- !.
check_at_monitor_call(Property, Post, Pre, Prog, S, Outcome, Witness, Verdict, Nodes, Ctx) :-
    (   \+ holds_once(Pre, S, Ctx)
    ->  Verdict = holds
    ;   outcome_configuration(Outcome, Prog, S, Prog1, S1)
    ->  resumed_check(Property, Post, Prog1, S1, Witness, Verdict, Nodes, Ctx)
    ;   Outcome = unrecoverable(_, Why)
    ->  (   Property == weak
        ->  Verdict = holds
        ;   Verdict = fails(no_program(Why))
        )
    ;   Verdict = holds                                  % impossible: nothing happened
    ).

%   Do(δ', s', s'') ∧ P(s'') for some s'' (weak, strong), and for even
%   stronger every terminating execution ending where P holds.  A
%   witness, an execution of δ' from s' found before, that ends where P
%   holds answers the first question without searching.
resumed_check(Property, Post, Prog, S, Witness, Verdict, Nodes, Ctx) :-
    (   witness_end(Witness, Prog, S, End),
        holds_once(Post, End, Ctx)
    ->  true
    ;   copy_term(Prog, Copy),
        terminates((Copy : ?(Post)), S, Ctx)
    ->  true
    ;   Verdict = fails(no_execution)
    ),
    (   nonvar(Verdict)
    ->  true
    ;   Property == even_stronger
    ->  every_execution(Prog, S, Post, Verdict, Nodes, Ctx)
    ;   Verdict = holds
    ).

%   Where the witness's execution ends, when it is one of Prog from S
%   (up to variable renaming).
witness_end(witness(P, S0, _, Steps), Prog, S, End) :-
    S0 == S,
    P =@= Prog,
    (   last(Steps, step(_, End, _)) -> true ; End = S ).

%   Every terminating execution of Prog from S ends where Post holds:
%   breadth-first over the configurations Trans reaches, each once, so
%   that a failing execution found is a shortest one.
every_execution(Prog, S, Post, Verdict, Nodes, Ctx) :-
    ctx_domain(Ctx, Domain),
    (   history_dependent(Domain) -> Identify = history ; Identify = world ),
    copy_term(Prog, Copy),
    with_search_table(lookahead, [], Table,
        executions([Copy-S], [], Identify, Table, Post, Nodes, S, Verdict, Ctx)).

executions([], [], _, _, _, _, _, holds, _) :- !.
executions([], Next, Identify, Table, Post, Nodes, S0, Verdict, Ctx) :- !,
    reverse(Next, Level),
    executions(Level, [], Identify, Table, Post, Nodes, S0, Verdict, Ctx).
executions([P-S|Rest], Next0, Identify, Table, Post, Nodes, S0, Verdict, Ctx) :-
    (   bounded_final(P, S, Ctx),
        \+ holds_once(Post, S, Ctx)
    ->  situation_actions(S0, Before, Ctx),
        situation_actions(S, After, Ctx),
        append(Before, Actions, After),
        Verdict = fails(bad_execution(Actions))
    ;   \+ within_node_budget(Table, Nodes)
    ->  format(string(Message),
               "the check of every execution of the resumed program stopped at its node budget of ~d configurations",
               [Nodes]),
        Verdict = unknown(Message)
    ;   findall(P1-S1, bounded_trans(P, S, P1, S1, Ctx), Steps),
        foldl(new_step(Identify, Table), Steps, Next0, Next),
        executions(Rest, Next, Identify, Table, Post, Nodes, S0, Verdict, Ctx)
    ).

new_step(Identify, Table, P-S, Next0, Next) :-
    configuration_key(Identify, P, S, Key),
    (   new_configuration(Table, Key, S)
    ->  Next = [P-S|Next0]
    ;   Next = Next0
    ).

holds_once(true, _, _) :- !.
holds_once(Cond, S, Ctx) :-
    \+ \+ holds(Cond, S, Ctx).

% ---------------------------------------------------------------------------
% The default postcondition

%!  final_test(+Prog, +Domain, -Cond) is semidet.
%
%   Cond is the test Prog ends in (Section 4.2's δ ; goal?), looking
%   through sequences and into the bodies of procedures it ends by
%   calling; fails when it ends in anything else.
final_test(Prog, Domain, Cond) :-
    final_test(Prog, Domain, Cond, 0).

final_test(?(Cond), _, Cond, _) :- !.
final_test((_ : Last), Domain, Cond, Depth) :- !,
    final_test(Last, Domain, Cond, Depth).
final_test(Call, Domain, Cond, Depth) :-
    Depth < 100,                                 % procedures that end by calling themselves
    callable(Call),
    \+ is_list(Call),
    clause(Domain:proc(Call, Body), true),
    Depth1 is Depth + 1,
    final_test(Body, Domain, Cond, Depth1).
