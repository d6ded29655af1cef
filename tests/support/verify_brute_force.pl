/*  verify_brute_force: Section 6's properties by brute force, to test
    golem verify (prolog/golem/verify.pl) against (tests/test_verify.cpp).

    Written apart from the verifier and as plainly as possible: every run
    of the closed loop is followed path by path, nothing is identified or
    remembered, every exogenous program of 1 to L exogenous actions is
    tried at every monitor call (the monitor itself says which cannot
    happen), and the properties are checked as Section 6 writes them,
    with the paper's Do (offline/4, depth-first) and its Monitor
    (monitor_exogenous/5):
      weak           Monitor gives δ' ⊃ ∃s''. Do(δ', s', s'') ∧ P(s'')
      strong         Monitor gives δ' ∧ ∃s''. Do(δ', s', s'') ∧ P(s'')
      even_stronger  strong ∧ ∀s'''. Do(δ', s', s''') ⊃ P(s''')
      system         a run that terminates ends where P holds
    Only for small programs without loops: Do is enumerated in full.
*/
:- module(verify_brute_force, [brute_force/4, brute_force_replay/5]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(option)).

% The semantics is loaded already (by the runtime): see its modules.
:- initialization(forall(member(M, [golem_context, golem_evaluator, golem_conditions, golem_transitions,
                                    golem_interpreters, golem_monitor, golem_programs]),
                         add_import_module(verify_brute_force, M, end))).

%!  brute_force(+Prog, +Options, -Answer, +Ctx) is det.
%
%   Options: property(P), post(Cond), pre(Cond) (default true),
%   disturbances(K), exo_length(L), max_steps(N) (N > 0).  Answer is
%   holds, or fails(Disturbances, Step): the fewest disturbances of a
%   failing monitor call (or, for system, end), and the fewest steps
%   among those.
brute_force(Prog, Options, Answer, Ctx) :-
    initial_situation(S0, Ctx),
    findall(K-Step, failure(Prog, S0, 0, 0, Options, K, Step, Ctx), Failures),
    (   Failures == []
    ->  Answer = holds
    ;   min_member(K-Step, Failures),
        Answer = fails(K, Step)
    ).

%   A failure on some run from (Prog, S), after Depth steps and K
%   disturbances: at a monitor call of the run, or at its end.
failure(Prog, S, K, Depth, Options, FK, FStep, Ctx) :-
    option(property(Property), Options),
    option(post(Post), Options),
    option(max_steps(MaxSteps), Options),
    (   final(Prog, S, Ctx)
    ->  Property == system,
        \+ holds(Post, S, Ctx),
        FK = K, FStep = Depth
    ;   Depth < MaxSteps,
        online_step(Prog, S, none, Prog1, S1, _, Ctx)
    ->  Depth1 is Depth + 1,
        happening(K, Options, Exo, K1, Ctx),
        monitor_exogenous(Exo, Prog1, S1, Outcome, Ctx),
        Outcome \= impossible(_),
        (   \+ call_holds(Property, Options, Prog1, S1, Outcome, Ctx)
        ->  FK = K1, FStep = Depth1
        ;   outcome_configuration(Outcome, Prog1, S1, Prog2, S2),
            failure(Prog2, S2, K1, Depth1, Options, FK, FStep, Ctx)
        )
    ).

%   What the world does at a monitor call: nothing, or (below the bound)
%   a sequence of 1 to L exogenous actions.
happening(K, _, noOp, K, _).
happening(K, Options, Exo, K1, Ctx) :-
    option(disturbances(MaxK), Options),
    K < MaxK,
    K1 is K + 1,
    option(exo_length(L), Options),
    ctx_domain(Ctx, Domain),
    findall(A, ( domain_action(Domain, exogenous, A), ground(A) ), Actions),
    between(1, L, Length),
    length(Sequence, Length),
    maplist(member_of(Actions), Sequence),
    sequence(Sequence, Exo).

member_of(List, X) :- member(X, List).

sequence([A], A).
sequence([A, B|As], A : Rest) :- sequence([B|As], Rest).

%   The property at one monitor call (the system property is one of runs).
call_holds(system, _, _, _, _, _).
call_holds(Property, Options, Prog, S, Outcome, Ctx) :-
    Property \== system,
    option(pre(Pre), Options, true),
    option(post(Post), Options),
    (   \+ holds_true(Pre, S, Ctx)
    ->  true
    ;   outcome_configuration(Outcome, Prog, S, Prog1, S1)
    ->  \+ \+ ( offline(Prog1, S1, S2, Ctx), holds(Post, S2, Ctx) ),
        (   Property == even_stronger
        ->  forall(offline(Prog1, S1, S3, Ctx), \+ \+ holds(Post, S3, Ctx))
        ;   true
        )
    ;   Property == weak                                  % unrecoverable: no program to resume with
    ).

holds_true(true, _, _) :- !.
holds_true(Cond, S, Ctx) :- \+ \+ holds(Cond, S, Ctx).

%!  brute_force_replay(+Prog, +Exos, +Options, -Fails, +Ctx) is det.
%
%   Follows the one run on which the monitor calls see Exos (one per
%   step), and Fails is true when its last call fails the property (or,
%   for system, when the run then terminates where P does not hold).
brute_force_replay(Prog, Exos, Options, Fails, Ctx) :-
    initial_situation(S0, Ctx),
    (   replay(Exos, Prog, S0, Options, Ctx)
    ->  Fails = true
    ;   Fails = false
    ).

replay([Exo|Exos], Prog, S, Options, Ctx) :-
    option(property(Property), Options),
    \+ final(Prog, S, Ctx),
    online_step(Prog, S, none, Prog1, S1, _, Ctx),
    monitor_exogenous(Exo, Prog1, S1, Outcome, Ctx),
    (   Exos == []
    ->  (   Property == system
        ->  outcome_configuration(Outcome, Prog1, S1, Prog2, S2),
            final(Prog2, S2, Ctx),
            option(post(Post), Options),
            \+ holds(Post, S2, Ctx)
        ;   \+ call_holds(Property, Options, Prog1, S1, Outcome, Ctx)
        )
    ;   outcome_configuration(Outcome, Prog1, S1, Prog2, S2),
        replay(Exos, Prog2, S2, Options, Ctx)
    ).
