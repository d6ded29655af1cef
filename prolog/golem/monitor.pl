/*  golem_monitor: execution monitoring, Sections 4.1 and 4.2.

    transEM/5 is one closed-loop step: a Trans step of the on-line
    interpreter (brave or cautious by the context's mode) followed by
    Monitor.  onlineEM/4 repeats it until the program is final, exactly
    as the paper's listings of the brave and cautious on-line execution
    monitors.  monitor/5 is the specific monitor of Section 4.2: perform
    the exogenous program (Do), and if it is Relevant (the rest of the
    program no longer terminates off-line) Recover by prefixing the
    shortest straight-line plan.

    The exogenous program comes from the context's source, and each step
    is told to the context's observer; this module itself never reads or
    prints.  monitor_exogenous/5 is the monitor for a given exogenous
    program, reporting what it did as a term, for callers (the C++
    runtime) that fetch exogenous input themselves.
*/
:- module(golem_monitor,
          [ transEM/5,                % +Prog, +S, -Prog1, -S1, +Ctx
            onlineEM/4,               % +Prog, +S0, -Sf, +Ctx
            monitor/5,                % +Prog, +S, -Prog1, -S1, +Ctx
            monitor_exogenous/5,      % +Exo, +Prog, +S, -Outcome, +Ctx
            monitor_exogenous/6,      % +Exo, +Prog, +S, -Outcome, -Witness, +Ctx
            exogenous_occurrence/4,   % +Exo, +S, -Occurrence, +Ctx
            occurrence_outcome/6,     % +Occurrence, +Prog, +S, -Outcome, -Witness, +Ctx
            relevant/4,               % +Prog, +S, +S1, +Ctx
            outcome_configuration/5   % +Outcome, +Prog, +S, -Prog1, -S1
          ]).

:- use_module(context).
:- use_module(transitions).
:- use_module(interpreters).
:- use_module(lookahead).
:- use_module(recovery).
:- use_module(explanation).
:- use_module(guards).
:- use_module(library(apply)).
:- use_module(library(lists)).

%!  transEM(+Prog, +S, -Prog1, -S1, +Ctx) is nondet.
%
%   TransEM(Prog, S, Prog1, S1): a step of the on-line interpreter, then
%   the monitor (brave or cautious TransEM of Section 4.1).
transEM(Prog, S, Prog2, S2, Ctx) :-
    online_trans(Prog, S, Prog1, S1, Ctx),
    monitor(Prog1, S1, Prog2, S2, Ctx).

%!  onlineEM(+Prog, +S0, -Sf, +Ctx) is semidet.
%
%   The on-line execution monitor: Sf is where the monitored execution
%   of Prog from S0 ends.  Fails when the program gets stuck or a
%   relevant disturbance cannot be repaired within the recovery bound.
onlineEM(Prog, S0, Sf, Ctx) :-
    final(Prog, S0, Ctx), S0 = Sf
    ;   online_step(Prog, S0, none, Prog1, S1, _, Ctx),   % the paper's cut: commit
        !,
        notify(step(Prog1, S0, S1), Ctx),
        monitor(Prog1, S1, Prog2, S2, Ctx), !,
        onlineEM(Prog2, S2, Sf, Ctx).

%!  monitor(+Prog, +S, -Prog1, -S1, +Ctx) is semidet.
%
%   Monitor(Prog, S, Prog1, S1), the monitor (1) of Section 4.1 with the
%   Relevant and Recover of Section 4.2; the exogenous program is asked
%   of the context's source.
monitor(Prog, S, Prog1, S1, Ctx) :-
    ctx_exogenous(Ctx, Source),
    call(Source, S, Exo),
    monitor_exogenous(Exo, Prog, S, Outcome, Ctx),
    notify(exogenous(Exo, Outcome), Ctx),
    outcome_configuration(Outcome, Prog, S, Prog1, S1).

%!  monitor_exogenous(+Exo, +Prog, +S, -Outcome, +Ctx) is det.
%
%   What the monitor does when exogenous program Exo (noOp: nothing)
%   happens in S while Prog remains to be done.  Outcome is one of
%     - no_exogenous                   nothing happened (and, for a program
%                                      with search blocks, none is broken)
%     - irrelevant(S1)                 Prog still terminates from S1 (its
%                                      guards do: golem_guards)
%     - recovered(S1, Plan, Prog1, Shortest)
%                                      Prog1 = plan : Prog terminates;
%                                      Shortest is false for an undo plan
%     - unrecoverable(S1, Why)         no plan: Why is bound(N) or
%                                      budget(nodes|seconds, Limit)
%     - impossible(Why)                Exo cannot happen in S; Why says
%                                      which action and which precondition
%   where S1 is the situation Exo leads to.  With search blocks, a block
%   the step before broke is recovered also when Exo is noOp (S1 = S).
monitor_exogenous(Exo, Prog, S, Outcome, Ctx) :-
    monitor_exogenous(Exo, Prog, S, Outcome, _, Ctx).

%!  monitor_exogenous(+Exo, +Prog, +S, -Outcome, -Witness, +Ctx) is det.
%
%   As monitor_exogenous/5; Witness is the execution by which Relevant
%   found an irrelevant disturbance harmless (golem_lookahead), for the
%   next cautious step, or none.
monitor_exogenous(Exo, Prog, S, Outcome, Witness, Ctx) :-
    exogenous_occurrence(Exo, S, Occurrence, Ctx),
    occurrence_outcome(Occurrence, Prog, S, Outcome, Witness, Ctx).

%!  exogenous_occurrence(+Exo, +S, -Occurrence, +Ctx) is det.
%
%   What exogenous program Exo did in S: none (noOp), occurred(S1) with
%   S1 the situation its first execution leads to, or impossible(Why).
%   An execution that has not ended within the context's inference
%   budget is a budget error: an exogenous program is what happened, so
%   it must end (while(true, ?(true)) does not).
exogenous_occurrence(noOp, _, none, _) :- !.
exogenous_occurrence(Exo, S, Occurrence, Ctx) :-
    ctx_budget(Ctx, budget(_, _, Inferences)),
    (   call_with_inference_limit(once(offline(Exo, S, S1, Ctx)), Inferences, Result)
    ->  (   Result == inference_limit_exceeded
        ->  format(string(Message),
                   "the exogenous program's execution stopped at its budget of ~d inferences without ending",
                   [Inferences]),
            throw(error(golem_error(budget, Message), _))
        ;   Occurrence = occurred(S1)
        )
    ;   impossibility(Exo, S, Why, Ctx),
        Occurrence = impossible(Why)
    ).

%!  occurrence_outcome(+Occurrence, +Prog, +S, -Outcome, -Witness, +Ctx) is det.
%
%   The monitor's outcome (as monitor_exogenous/6) once the exogenous
%   program's Occurrence in S is known.
occurrence_outcome(none, Prog, S, Outcome, Witness, Ctx) :-
    (   guards(Prog, S, Guards, Ctx),
        Guards = blocks(_),                     % a step of another branch may have broken a block
        guarded_outcome(Guards, Prog, S, S, Outcome0, Witness0, Ctx),
        Outcome0 \= irrelevant(_)
    ->  Outcome = Outcome0,
        Witness = Witness0
    ;   Outcome = no_exogenous,
        Witness = none
    ).
occurrence_outcome(impossible(Why), _, _, impossible(Why), none, _).
occurrence_outcome(occurred(S1), Prog, S, Outcome, Witness, Ctx) :-
    discrepancy_outcome(Prog, S, S1, Outcome, Witness, Ctx).

%   The paper's Relevant and Recover for the whole program, or for each
%   search block in progress (golem_guards).
discrepancy_outcome(Prog, S, S1, Outcome, Witness, Ctx) :-
    guards(Prog, S1, Guards, Ctx),
    guarded_outcome(Guards, Prog, S, S1, Outcome, Witness, Ctx).

guarded_outcome(whole, Prog, S, S1, Outcome, Witness, Ctx) :-
    (   relevance(Prog, S1, Irrelevant, Ctx),
        Irrelevant = irrelevant(Witness0)
    ->  Outcome = irrelevant(S1),
        Witness = Witness0
    ;   recovery_outcome(Prog, S, S1, Outcome, Witness, Ctx)
    ).
guarded_outcome(blocks(Blocks), Prog, S, S1, Outcome, none, Ctx) :-
    include(block_relevant(S1, Ctx), Blocks, Relevant),
    (   Relevant == []
    ->  Outcome = irrelevant(S1)
    ;   blocks_recovery(Relevant, Prog, S, S1, [], true, Outcome, Ctx)
    ).

block_relevant(S1, Ctx, _-Body) :-
    relevance(Body, S1, Answer, Ctx),
    Answer == relevant.

%   Each relevant block gets its own first shortest plan, prefixed to its
%   remainder; Plans gathers them in block order (the outcome's plan).
%   The first block that no plan repairs makes the disturbance
%   unrecoverable.
blocks_recovery([], Prog, _, S1, Plans, Shortest, recovered(S1, Plan, Prog, Shortest), _) :-
    append(Plans, Plan).
blocks_recovery([Path-Body|Blocks], Prog, S, S1, Plans, Shortest0, Outcome, Ctx) :-
    recover(Body, S, S1, Result, Ctx),
    (   Result = recovered(Plan, Body1, Shortest1)
    ->  replace_block(Prog, Path, Body1, Prog1),
        append(Plans, [Plan], Plans1),
        (   Shortest1 == true -> Shortest = Shortest0 ; Shortest = false ),
        blocks_recovery(Blocks, Prog1, S, S1, Plans1, Shortest, Outcome, Ctx)
    ;   Result = none(Why),
        Outcome = unrecoverable(S1, Why)
    ).

%   Relevant, keeping the execution found when the disturbance is not:
%   the check runs on a copy of Prog, so that it binds nothing in the
%   program the robot resumes (as \+ offline does).
relevance(Prog, S1, Answer, Ctx) :-
    copy_term(Prog, Copy),
    (   terminates(Copy, S1, Witness, Ctx)
    ->  Answer = irrelevant(Witness)
    ;   Answer = relevant
    ).

recovery_outcome(Prog, S, S1, Outcome, Witness, Ctx) :-
    recover(Prog, S, S1, Result, Witness, Ctx),
    (   Result = recovered(Plan, Prog1, Shortest)
    ->  Outcome = recovered(S1, Plan, Prog1, Shortest)
    ;   Result = none(Why),
        Outcome = unrecoverable(S1, Why)
    ).

%!  relevant(+Prog, +S, +S1, +Ctx) is semidet.
%
%   Relevant(Prog, S, S1) of Section 4.2: Prog has no terminating
%   off-line execution from S1.
relevant(Prog, _S, S1, Ctx) :-
    \+ terminates(Prog, S1, Ctx).

%!  outcome_configuration(+Outcome, +Prog, +S, -Prog1, -S1) is semidet.
%
%   The configuration execution resumes in; fails when there is none.
%   An exogenous program that cannot happen is ignored: the robot's
%   model stays as it was.
outcome_configuration(no_exogenous, Prog, S, Prog, S).
outcome_configuration(impossible(_), Prog, S, Prog, S).
outcome_configuration(irrelevant(S1), Prog, _, Prog, S1).
outcome_configuration(recovered(S1, _, Prog1, _), _, _, Prog1, S1).

%!  notify(+Event, +Ctx) is det.
notify(Event, Ctx) :-
    ctx_observer(Ctx, Observer),
    ignore(call(Observer, Event)).
