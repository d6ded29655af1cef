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
    store), and configurations are taken in order of disturbances, then
    steps, so that the first violation found is one with the fewest
    disturbances and, among those, the fewest steps.  At one monitor call,
    two exogenous programs that lead to the same world lead to the same
    answer of the monitor (it reads only the world), so only the first of
    them is examined.

    Symmetry reduction is not applied: the monitor's recovery takes the
    first shortest plan in declaration order, which does not commute with
    swapping interchangeable objects, so the run from a swapped world is
    not the swapped run, and a reduced search would examine
    configurations no run reaches.
*/
:- module(golem_verify,
          [ verify/4,                 % +Prog, +Options, -Answer, +Ctx
            final_test/3,             % +Prog, +Domain, -Cond
            check_at_monitor_call/9   % +Property, +Post, +Pre, +Prog, +S, +Outcome, -Verdict, +Nodes, +Ctx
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
:- use_module(library(heaps)).
:- use_module(library(option)).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).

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
%                             these (default: all declared)
%     - max_steps(N)          most steps of a run (0: no limit; default 0)
%     - max_configurations(M) budget of configurations (0: none; default 1000000)
%     - seconds(T)            budget of seconds (0: none; default 0)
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
%   Stats is a dict: configurations, disturbances, worlds, and the ends
%   of runs met: final, stuck, unrecoverable, cut (at max_steps); depth,
%   the most steps of a configuration examined.
verify(Prog, Options, Answer, Ctx) :-
    verify_spec(Options, Spec),
    (   native_available, ctx_evaluator(Ctx, golem_native)
    ->  true
    ;   throw(error(golem_error(usage, "golem verify identifies worlds in the native store: it needs the native evaluator"), _))
    ),
    ctx_domain(Ctx, Domain),
    (   history_dependent(Domain)
    ->  Identify = history
    ;   Identify = world
    ),
    initial_situation(S0, Ctx),
    get_time(Start),
    Counts = counts(0, 0, 0, 0, 0, 0, 0, 0),
    with_search_table(verify, [], Visited,
        with_search_table(verify, [], Worlds,
            ( singleton_heap(Heap, p(0, 0, 0), state(0, 0, Prog, S0, none, [])),
              Search = search(Spec, Identify, Visited, Worlds, Counts, Start),
              explore(Heap, 1, Search, Answer0, Ctx) ))),
    counts_dict(Counts, Stats),
    answer_with(Answer0, Stats, Answer).

answer_with(holds, Stats, holds(Stats)).
answer_with(fails(Counterexample), Stats, fails(Counterexample, Stats)).
answer_with(unknown(Budget), Stats, unknown(Budget, Stats)).

verify_spec(Options, spec(Property, Post, Pre, K, L, Patterns, MaxSteps, MaxConfigurations, Seconds)) :-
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
    must_be(number, Seconds).

% counts(Configurations, Disturbances, Worlds, Final, Stuck, Unrecoverable, Cut, Depth)
count(Counts, Which) :-
    count_arg(Which, I),
    arg(I, Counts, N0),
    N is N0 + 1,
    nb_setarg(I, Counts, N).

count_arg(configurations, 1).
count_arg(disturbances, 2).
count_arg(worlds, 3).
count_arg(final, 4).
count_arg(stuck, 5).
count_arg(unrecoverable, 6).
count_arg(cut, 7).

deepest(Counts, Depth) :-
    arg(8, Counts, D0),
    (   Depth > D0 -> nb_setarg(8, Counts, Depth) ; true ).

counts_dict(counts(C, D, W, F, St, U, Cut, Depth),
            _{configurations: C, disturbances: D, worlds: W, final: F, stuck: St, unrecoverable: U, cut: Cut,
              depth: Depth}).

% ---------------------------------------------------------------------------
% The closed loop, configuration by configuration

%   The heap holds what is still to be examined, in order of
%   (disturbances, steps, the order it was made in):
%     - state(K, Depth, Prog, S, Witness, Exos): a configuration reached
%       with K disturbances after Depth steps, Exos the exogenous programs
%       of its monitor calls, newest first;
%     - call(K, Depth, Prog, S, Witness, Exo, Occurrence, Exos): the
%       monitor call after step Depth that left (Prog, S), with exogenous
%       program Exo, the K-th disturbance (or noOp).
%   A monitor call is checked when it comes off the heap, not when the
%   step before it is taken, so that every call with fewer disturbances,
%   and every call with as many after fewer steps, is checked before it.
explore(Heap0, Made0, Search, Answer, Ctx) :-
    (   get_from_heap(Heap0, _, Item, Heap1)
    ->  (   over_budget(Search, Budget)
        ->  Answer = unknown(Budget)
        ;   catch(examine(Item, Search, Result, Ctx), error(golem_error(budget, Message), _),
                  Result = unknown(check(Message))),
            (   Result = next(Items)
            ->  foldl(push_item, Items, Heap1-Made0, Heap2-Made),
                explore(Heap2, Made, Search, Answer, Ctx)
            ;   Answer = Result
            )
        )
    ;   Answer = holds
    ).

push_item(Item, Heap0-Made0, Heap-Made) :-
    arg(1, Item, K),
    arg(2, Item, Depth),
    add_to_heap(Heap0, p(K, Depth, Made0), Item, Heap),
    Made is Made0 + 1.

over_budget(search(Spec, _, _, _, Counts, Start), Budget) :-
    Spec = spec(_, _, _, _, _, _, _, MaxConfigurations, Seconds),
    arg(1, Counts, Examined),
    (   MaxConfigurations > 0, Examined >= MaxConfigurations
    ->  Budget = configurations(MaxConfigurations)
    ;   Seconds > 0, get_time(Now), Now - Start > Seconds
    ->  Budget = seconds(Seconds)
    ).

%   What one item leads to: next(Items) to examine, or the answer
%   (fails(...) or unknown(...)) when it settles it.
examine(state(K, Depth, Prog, S, Witness, Exos), Search, Result, Ctx) :-
    Search = search(Spec, Identify, Visited, Worlds, Counts, _),
    Spec = spec(Property, Post, _, _, _, _, MaxSteps, _, _),
    state_key(Identify, MaxSteps, K, Prog, S, Key),
    (   \+ new_configuration(Visited, Key, S)
    ->  Result = next([])
    ;   count(Counts, configurations),
        search_depth(Visited, Depth),
        within_node_budget(Visited, 0),                   % a tick, for progress reports
        deepest(Counts, Depth),
        (   new_world(Worlds, S) -> count(Counts, worlds) ; true ),
        (   bounded_final(Prog, S, Ctx)
        ->  count(Counts, final),
            (   Property == system,
                \+ holds_once(Post, S, Ctx)
            ->  reverse(Exos, Calls),
                Result = fails(counterexample(Calls, Depth, terminated, bad_end))
            ;   Result = next([])
            )
        ;   MaxSteps > 0, Depth >= MaxSteps
        ->  count(Counts, cut),
            Result = next([])
        ;   online_step(Prog, S, Witness, Prog1, S1, Witness1, Ctx)
        ->  Depth1 is Depth + 1,
            findall(Exo-Occurrence, disturbance(Spec, K, S1, Exo, Occurrence, Ctx), Disturbances0),
            distinct_worlds(Disturbances0, Disturbances),
            maplist(monitor_call(K, Depth1, Prog1, S1, Witness1, Exos), Disturbances, Calls),
            Result = next(Calls)
        ;   count(Counts, stuck),
            Result = next([])
        )
    ).
examine(call(K, Depth, Prog, S, Witness, Exo, Occurrence, Exos), Search, Result, Ctx) :-
    Search = search(Spec, _, _, _, Counts, _),
    Spec = spec(Property, Post, Pre, _, _, _, _, _, _),
    (   Exo == noOp -> true ; count(Counts, disturbances) ),
    occurrence_outcome(Occurrence, Prog, S, Outcome, Witness0, Ctx),
    (   Outcome == no_exogenous -> Witness1 = Witness ; Witness1 = Witness0 ),
    ctx_budget(Ctx, budget(Nodes, _, _)),
    check_at_monitor_call(Property, Post, Pre, Prog, S, Outcome, Verdict, Nodes, Ctx),
    (   Verdict \== holds
    ->  reverse([Exo|Exos], Calls),
        monitor_did(Outcome, Did),
        verdict_result(Verdict, Calls, Depth, Did, Result)
    ;   outcome_configuration(Outcome, Prog, S, Prog1, S1)
    ->  Result = next([state(K, Depth, Prog1, S1, Witness1, [Exo|Exos])])
    ;   count(Counts, unrecoverable),
        Result = next([])
    ).

monitor_call(K, Depth, Prog, S, Witness, Exos, Exo-Occurrence, call(K1, Depth, Prog, S, Witness, Exo, Occurrence, Exos)) :-
    (   Exo == noOp -> K1 = K ; K1 is K + 1 ).

%   The program up to variable renaming and the world (or history), and
%   the disturbances so far when runs are cut at a number of steps: a
%   configuration met again with fewer disturbances has more steps left
%   only then.
state_key(Identify, MaxSteps, K, Prog, S, Key) :-
    configuration_key(Identify, Prog, S, Key0),
    (   MaxSteps > 0
    ->  format(string(Key), "~w ~d", [Key0, K])
    ;   Key = Key0
    ).

%!  disturbance(+Spec, +K, +S, -Exo, -Occurrence, +Ctx) is nondet.
%
%   What the world may do at a monitor call in S after K disturbances:
%   nothing (noOp), or, while K is below the bound, an exogenous program
%   of 1 to L actions, shortest first, each in declaration order and
%   possible where it happens.
disturbance(_, _, _, noOp, none, _).
disturbance(spec(_, _, _, MaxK, L, Patterns, _, _, _), K, S, Exo, occurred(S1), Ctx) :-
    K < MaxK,
    ctx_domain(Ctx, Domain),
    findall(A, ( domain_action(Domain, exogenous, A), ground(A), tried(Patterns, A) ), Actions0),
    list_to_set(Actions0, Actions),
    between(1, L, Length),
    length(Exos, Length),
    possible_sequence(Exos, Actions, S, S1, Ctx),
    sequence_program(Exos, Exo).

tried(all, _).
tried(Patterns, A) :-
    is_list(Patterns),
    member(Pattern, Patterns),
    subsumes_term(Pattern, A), !.

possible_sequence([], _, S, S, _).
possible_sequence([A|As], Actions, S, Sn, Ctx) :-
    member(A, Actions),
    possible(A, S, Ctx),
    successor(A, S, S1, Ctx),
    possible_sequence(As, Actions, S1, Sn, Ctx).

%   The first exogenous program to each world (noOp, which the monitor
%   treats as nothing having happened, is kept apart).
distinct_worlds(Disturbances0, Disturbances) :-
    with_search_table(verify, [], Seen,
        include(first_to_world(Seen), Disturbances0, Disturbances)).

first_to_world(_, _-none).
first_to_world(Seen, _-occurred(S1)) :-
    new_world(Seen, S1).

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

%!  check_at_monitor_call(+Property, +Post, +Pre, +Prog, +S, +Outcome, -Verdict, +Nodes, +Ctx) is det.
%
%   Whether the monitor call that gave Outcome (monitor_exogenous/6) for
%   Prog after the step that left S has the Property, with P = Post and
%   Q(δ, s, s') = Pre holding in s.  Verdict is holds, fails(Why) (see
%   verify/4) or unknown(Message), when the check of every execution of
%   δ' stops at Nodes configurations.  The system property is a property
%   of runs, not of monitor calls: it holds at each of them.
check_at_monitor_call(system, _, _, _, _, _, holds, _, _) :- !.
check_at_monitor_call(Property, Post, Pre, Prog, S, Outcome, Verdict, Nodes, Ctx) :-
    (   \+ holds_once(Pre, S, Ctx)
    ->  Verdict = holds
    ;   outcome_configuration(Outcome, Prog, S, Prog1, S1)
    ->  resumed_check(Property, Post, Prog1, S1, Verdict, Nodes, Ctx)
    ;   Outcome = unrecoverable(_, Why)
    ->  (   Property == weak
        ->  Verdict = holds
        ;   Verdict = fails(no_program(Why))
        )
    ;   Verdict = holds                                  % impossible: nothing happened
    ).

%   Do(δ', s', s'') ∧ P(s'') for some s'' (weak, strong), and for even
%   stronger every terminating execution ending where P holds.
resumed_check(Property, Post, Prog, S, Verdict, Nodes, Ctx) :-
    copy_term(Prog, Copy),
    (   \+ terminates((Copy : ?(Post)), S, Ctx)
    ->  Verdict = fails(no_execution)
    ;   Property == even_stronger
    ->  every_execution(Prog, S, Post, Verdict, Nodes, Ctx)
    ;   Verdict = holds
    ).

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
