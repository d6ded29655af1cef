/*  golem_embedding: what the C++ runtime calls (docs/design.md, "A
    monitored step" and "The C++/Prolog boundary").

    The C++ side drives a monitored execution one TransEM step at a
    time, because between the Trans step and the monitor it performs the
    action in the world and asks its exogenous source what happened.
    golem_step/5 is the committed Trans step of the on-line interpreter
    (brave or cautious), golem_exogenous_occurrence/4 and golem_monitor/7 the monitor for a given
    exogenous program; together they are transEM/5 of golem_monitor.

    Every predicate here takes its inputs first and its outputs last (the
    C++ helper detail::Call relies on that).  The step and the monitor
    answer with dicts whose keys are documented below, never with the
    semantics' own terms, and every message a user reads is written here
    in Prolog.
*/
:- module(golem_embedding,
          [ golem_load_domain/4,      % +File, +Module, +Options, -Warnings
            golem_read_program/4,     % +Text, +Module, +Role, -Prog
            golem_check_program/3,    % +Prog, +Module, +Role
            golem_default_program/2,  % +Module, -Prog
            golem_drawings/2,         % +Module, -Drawings
            golem_domain_summary/2,   % +Module, -Text
            golem_drawing_texts/3,    % +S, +Ctx, -Texts
            golem_make_context/2,     % +Options, -Ctx
            golem_initial_situation/2,% +Ctx, -S0
            golem_step/5,             % +Prog, +S, +Witness0, +Ctx, -Step
            golem_exogenous_occurrence/4,% +Exo, +S, +Ctx, -Occurrence
            golem_failure_occurrence/4,  % +Exo, +S, +Ctx, -Occurrence
            golem_action_names/2,     % +Module, -NameArities
            golem_monitor/7,          % +Exo, +Occurrence, +Prog, +S, +Witness0, +Ctx, -Report
            golem_situation_actions/3,% +S, +Ctx, -Actions
            golem_situation_term/3,   % +S, +Ctx, -Term
            golem_program_text/2,     % +Prog, -String
            golem_program_writeq/2,   % +Prog, -String
            golem_holds_text/3,       % +Text, +S, +Ctx
            golem_error_message/2,    % +Exception, -String
            golem_error_info/5,       % +Exception, -Kind, -File, -Line, -Msg
            golem_sequence_programs/2,% +Programs, -Prog
            golem_possible_actions/4, % +S, +Role, +Ctx, -Actions
            golem_successor/4,        % +S, +Action, +Ctx, -S1
            golem_exogenous_impossibility/4, % +Exo, +S, +Ctx, -Why
            golem_primitive_fluents/2,% +Module, -Fluents
            golem_read_atoms/3,       % +Texts, +Module, -Atoms
            golem_discrepancies/5,    % +S, +Sensed, +Observed, +Ctx, -Prog
            golem_fluent_atoms/5,     % +Name, +Arity, +S, +Ctx, -Atoms
            golem_world_atoms/3,      % +S, +Ctx, -Atoms
            golem_native_problem/2,   % +Module, -Problem
            golem_verify/4,           % +Prog, +Options, +Ctx, -Report
            golem_garbage_collect_atoms/0
          ]).

:- use_module(syntax).
:- use_module(input_limits).
:- use_module(context).

% Programs and conditions are written (writeq, traces) with the paper's
% operators wherever they are printed from.
:- initialization(forall(golem_operator(P, T, N), op(P, T, user:N))).
:- use_module(domain).
:- use_module(declarations, [check_inferences/1]).
:- use_module(programs).
:- use_module(evaluator).
:- use_module(conditions).
:- use_module(transitions).
:- use_module(interpreters).
:- use_module(lookahead).
:- use_module(explanation, [blocked_step/4, unchanging_block/3]).
:- use_module(monitor).
:- use_module(guards, [has_search_block/2, has_interrupts/2]).
:- use_module(observation).
:- use_module(progression).
:- use_module(frame_axioms, []).              % called by the native store (store.cpp)
:- use_module(verify).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(library(option)).

golem_load_domain(File, Module, Options, Warnings) :-
    load_domain(File, Module, Options, Warnings).

golem_read_program(Text, Module, Role, Prog) :-
    read_program_text(Text, Module, Role, Prog).

golem_check_program(Prog, Module, Role) :-
    check_program(Prog, Module, Role).

%!  golem_default_program(+Module, -Prog) is semidet.
golem_default_program(Module, Prog) :-
    once(Module:default_program(Prog)).

%!  golem_domain_summary(+Module, -Text) is det.
%
%   What golem check says of a domain that loads: its actions by name and
%   arity (from the clause heads, without enumerating their instances),
%   and how many fluents, defined fluents and procedures it declares.
golem_domain_summary(Module, Text) :-
    head_schemas(Module, primitive_action, Actions),
    head_schemas(Module, exogenous_action, Exogenous0),
    (   Exogenous0 == []
    ->  Exogenous = "the primitive actions"
    ;   atomic_list_concat(Exogenous0, ', ', Exogenous)
    ),
    atomic_list_concat(Actions, ', ', ActionText),
    aggregate_all(count, clause(Module:fluent(_), true), Fluents),
    aggregate_all(count, clause(Module:defined_fluent(_), true), Defined),
    aggregate_all(count, clause(Module:proc(_, _), _), Procedures),
    format(string(Text), "actions ~w; exogenous ~w; ~d fluents, ~d defined; ~d procedures",
           [ActionText, Exogenous, Fluents, Defined, Procedures]).

head_schemas(Module, Declaration, Schemas) :-
    Head =.. [Declaration, Action],
    findall(Schema,
            ( clause(Module:Head, _), callable(Action), functor(Action, Name, Arity),
              format(atom(Schema), "~w/~d", [Name, Arity]) ),
            Schemas0),
    list_to_set(Schemas0, Schemas).

%!  golem_drawings(+Module, -Drawings) is det.
%
%   How the run report draws the domain's world (drawing/1, checked when
%   the domain was loaded), in declaration order.
golem_drawings(Module, Drawings) :-
    findall(Drawing, Module:drawing(Drawing), Drawings).

%!  golem_drawing_texts(+S, +Ctx, -Texts) is det.
%
%   The domain's drawings of the world in S in words, for the readable
%   trace's summary: towers(On, Base) as its towers, bottom block first;
%   places(At) as what is where.
golem_drawing_texts(S, Ctx, Texts) :-
    ctx_domain(Ctx, D),
    golem_world_atoms(S, Ctx, World),
    findall(Text, ( D:drawing(Drawing), drawing_text(Drawing, World, Text) ), Texts).

drawing_text(towers(On, Base), World, Text) :-
    findall(Tower,
            ( member(Atom, World),
              Atom =.. [Base, Bottom],
              tower_from(Bottom, On, World, [Bottom], Tower) ),
            Towers),
    maplist(words, Towers, TowerTexts),
    atomic_list_concat(TowerTexts, '; ', Joined),
    format(string(Text), "towers, bottom first: ~w", [Joined]).
drawing_text(places(At), World, Text) :-
    findall(Where,
            ( member(Atom, World),
              (   Atom =.. [At, Thing, Place]
              ->  format(string(Where), "~q at ~q", [Thing, Place])
              ;   Atom =.. [At, Place],
                  format(string(Where), "~q", [Place])
              ) ),
            Wheres),
    atomic_list_concat(Wheres, ', ', Joined),
    format(string(Text), "~w: ~w", [At, Joined]).

%   The tower that stands on Bottom, bottom first (Seen, top first, guards
%   against a world whose stacking goes round in a circle).
tower_from(Block, On, World, Seen, Tower) :-
    (   member(Atom, World),
        Atom =.. [On, Above, Block],
        \+ memberchk(Above, Seen)
    ->  tower_from(Above, On, World, [Above|Seen], Tower)
    ;   reverse(Seen, Tower)
    ).

words(Terms, Text) :-
    maplist(quoted_text, Terms, Words),
    atomic_list_concat(Words, ' ', Text).

quoted_text(Term, Text) :-
    format(string(Text), "~q", [Term]).

golem_make_context(Options, Ctx) :-
    golem_context(Options, Ctx).

golem_initial_situation(Ctx, S0) :-
    initial_situation(S0, Ctx).

%!  golem_step(+Prog, +S, +Witness0, +Ctx, -Step) is det.
%
%   The committed step of the on-line interpreter from (Prog, S).  Step is
%   a dict with key result, one of
%     - final: Prog may terminate in S; the run is over.  message.
%     - stuck: no step the interpreter may commit to.  message.
%     - step: kind (action or test), action (the action, or none),
%       program and situation (the configuration after the step), and
%       witness (what the next step may reuse; see golem_lookahead).
%   Witness0 is what the previous step or monitor left (none at first).
golem_step(Prog, S, Witness0, Ctx, Step) :-
    trim_grown_stacks,
    (   bounded_final(Prog, S, Ctx)
    ->  Step = _{result: final, message: "the program terminated"}
    ;   online_step(Prog, S, Witness0, Prog1, S1, Witness, Ctx)
    ->  (   last_action(S1, S, A, Ctx)
        ->  Kind = action, Action = A
        ;   Kind = test, Action = none
        ),
        Step = _{result: step, kind: Kind, action: Action, program: Prog1, situation: S1, witness: Witness}
    ;   ctx_mode(Ctx, Mode),
        stuck_message(Mode, Prog, S, Ctx, Message),
        Step = _{result: stuck, message: Message}
    ).

%   A monitor call's searches leave the stacks as large as they grew,
%   and SWI-Prolog 9.0.4 started from golem's compiled state copied them
%   whole at the next nested query: 1.1 s and 256 MiB more peak memory
%   after a depth-5 recovery (docs/performance.md).  Between queries
%   they are trimmed cheaply; only when they grew past what steps need,
%   since trimming at every step cost the Section 5.2 trace 70%.
trim_grown_stacks :-
    statistics(global, Global),
    statistics(trail, Trail),
    (   Global + Trail > 16 * 1024 * 1024
    ->  trim_stacks
    ;   true
    ).

stuck_message(cautious, Prog, S, Ctx, Message) :-
    (   \+ bounded_trans(Prog, S, _, _, Ctx),
        explained_block(Prog, S, Ctx, Why)
    ->  format(string(Message), "no step of the program is possible: ~w", [Why])
    ;   has_interrupts(Prog, Ctx),
        \+ has_search_block(Prog, Ctx)
    ->  Message = "no step of the program leads to a terminating execution (its interrupts never end: put its tasks in search blocks, or run it with --mode brave; docs/design.md, \"Programs that never end\")"
    ;   within_step_budget(first_choices_dead_end(Prog, S, Ctx, Done, Why), Ctx)
    ->  (   Done == []
        ->  format(string(Message), "no step of the program leads to a terminating execution (taking its first choices off-line: ~w)",
                   [Why])
        ;   sequence_program(Done, Path),
            program_writeq(Path, PathText),
            format(string(Message), "no step of the program leads to a terminating execution (taking its first choices off-line, after ~w: ~w)",
                   [PathText, Why])
        )
    ;   Message = "no step of the program leads to a terminating execution"
    ).

stuck_message(brave, Prog, S, Ctx, Message) :-
    (   explained_block(Prog, S, Ctx, Why)
    ->  format(string(Message), "no step of the program is possible (the brave interpreter reached a dead end): ~w", [Why])
    ;   Message = "no step of the program is possible (the brave interpreter reached a dead end)"
    ).

%   Where the program gets stuck off-line when it takes the first step
%   Trans offers each time (the brave interpreter's path, not run): the
%   actions done on the way, oldest first, and why the next thing cannot
%   be done.  Fails when that path terminates or gets no explanation.
first_choices_dead_end(Prog, S, Ctx, Done, Why) :-
    first_choices_dead_end(Prog, S, S, Ctx, Done, Why).

first_choices_dead_end(Prog, S0, S, Ctx, Done, Why) :-
    \+ bounded_final(Prog, S, Ctx),
    (   once(bounded_trans(Prog, S, Prog1, S1, Ctx))
    ->  first_choices_dead_end(Prog1, S0, S1, Ctx, Done, Why)
    ;   blocked_step(Prog, S, Why, Ctx),
        situation_actions(S0, Before, Ctx),
        situation_actions(S, After, Ctx),
        append(Before, Done, After)
    ).

%   Why the first thing Prog would do cannot be done (golem_explanation),
%   within the step's inference budget; fails when that cannot be told.
explained_block(Prog, S, Ctx, Why) :-
    within_step_budget(blocked_step(Prog, S, Why0, Ctx), Ctx),
    Why = Why0.

%   Goal (an explanation) succeeds within the step's inference budget;
%   one that raises or runs out fails.
within_step_budget(Goal, Ctx) :-
    ctx_budget(Ctx, budget(_, _, Inferences)),
    catch(call_with_inference_limit(Goal, Inferences, Result), _, fail),
    Result \== inference_limit_exceeded.

%!  golem_monitor(+Exo, +Occurrence, +Prog, +S, +Witness0, +Ctx, -Report) is det.
%
%   The monitor for exogenous program Exo, which did Occurrence
%   (golem_exogenous_occurrence/4), after a step that left (Prog, S).
%   Report is a dict:
%     - outcome: none, irrelevant, recovered, unrecoverable or impossible
%       (monitor_exogenous/6)
%     - actions: the actions Exo performed (a list)
%     - program, situation: the configuration to resume in (after an
%       unrecoverable disturbance: the program that can no longer
%       terminate, and the situation the disturbance led to)
%     - plan (a list of actions) and shortest (true, or false for an
%       undo plan): the recovery, when recovered
%     - reason: why Exo is impossible or unrecoverable (a string; "")
%     - message: how the run ends, when unrecoverable (a string; "")
%     - witness: what the next step may reuse: Witness0 when nothing
%       happened, the relevance check's after an irrelevant disturbance,
%       the fast recovery search's after a recovery it found (recover/6),
%       otherwise none.
%!  golem_exogenous_occurrence(+Exo, +S, +Ctx, -Occurrence) is det.
%
%   What exogenous program Exo did in S (exogenous_occurrence/4): none,
%   occurred(S1) or impossible(Why).  The monitor asks this first, so
%   that a run stopped while it checks relevance or recovers ends in the
%   situation the disturbance led to.
golem_exogenous_occurrence(Exo, S, Ctx, Occurrence) :-
    exogenous_occurrence(Exo, S, Occurrence, Ctx).

%!  golem_exogenous_impossibility(+Exo, +S, +Ctx, -Why) is semidet.
%
%   Exo could not have happened in S, because of Why (a string).
golem_exogenous_impossibility(Exo, S, Ctx, Why) :-
    exogenous_occurrence(Exo, S, impossible(Why), Ctx).

%!  golem_failure_occurrence(+Exo, +S, +Ctx, -Occurrence) is det.
%
%   What happened when the robot's action failed in S: the world did not
%   do the action, and did Exo instead (noOp: nothing).  The world is in
%   S, or where Exo leads from S: an occurrence either way, so that the
%   monitor asks Relevant of the program advanced past the action (its
%   model had do(A, S); the world is not there).
golem_failure_occurrence(Exo, S, Ctx, Occurrence) :-
    exogenous_occurrence(Exo, S, Occurrence0, Ctx),
    (   Occurrence0 == none
    ->  Occurrence = occurred(S)
    ;   Occurrence = Occurrence0
    ).

%!  golem_action_names(+Module, -NameArities) is det.
%
%   The names and arities (Name-Arity pairs, sorted) of the domain's
%   primitive actions, for checking that each has a handler.  Found
%   within the check budget of declarations (golem_declarations).
golem_action_names(Module, NameArities) :-
    check_inferences(Limit),
    call_with_inference_limit(
        findall(Name-Arity, ( Module:primitive_action(A), callable(A), functor(A, Name, Arity) ), Pairs),
        Limit, Result),
    (   Result == inference_limit_exceeded
    ->  format(string(Message), "primitive_action/1 did not answer within ~D inferences (does it loop?)", [Limit]),
        throw(error(golem_error(budget, Message), _))
    ;   sort(Pairs, NameArities)
    ).

golem_monitor(Exo, Occurrence, Prog, S, Witness0, Ctx, Report) :-
    occurrence_outcome(Occurrence, Prog, S, Outcome, Witness1, Ctx),
    (   Outcome == no_exogenous
    ->  Witness = Witness0
    ;   Witness = Witness1
    ),
    exogenous_actions(Outcome, S, Actions, Ctx),
    outcome_report(Outcome, Exo, Prog, S, Ctx, Report0),
    outcome_budget(Outcome, Budget),
    Report = Report0.put(_{actions: Actions, witness: Witness, budget: Budget}).

%   The budget (nodes or seconds) at which the recovery search stopped
%   without an answer, or none.
outcome_budget(Outcome, Budget) :-
    (   Outcome = unrecoverable(_, budget(Which, _))
    ->  Budget = Which
    ;   Budget = none
    ).

outcome_report(no_exogenous, _, Prog, S, _,
               _{outcome: none, program: Prog, situation: S, plan: [], shortest: true, reason: "", message: ""}).
outcome_report(irrelevant(S1), _, Prog, _, _,
               _{outcome: irrelevant, program: Prog, situation: S1, plan: [], shortest: true, reason: "", message: ""}).
outcome_report(recovered(S1, Plan, Prog1, Shortest), _, _, _, _,
               _{outcome: recovered, program: Prog1, situation: S1, plan: Plan, shortest: Shortest, reason: "",
                 message: ""}).
outcome_report(impossible(Why), _, Prog, S, _,
               _{outcome: impossible, program: Prog, situation: S, plan: [], shortest: true, reason: Why, message: ""}).
outcome_report(unrecoverable(S1, Why), Exo, Prog, _, Ctx,
               _{outcome: unrecoverable, program: Prog, situation: S1, plan: [], shortest: true, reason: Reason,
                 message: Message}) :-
    unrecoverable_reason(Why, Reason),
    (   has_search_block(Prog, Ctx)
    ->  What0 = "a search block in progress can no longer terminate"
    ;   What0 = "the program can no longer terminate"
    ),
    (   \+ bounded_trans(Prog, S1, _, _, Ctx),       % and it cannot even take its next step: say why
        explained_block(Prog, S1, Ctx, Blocked)
    ->  (   within_step_budget(unchanging_block(Prog, S1, Ctx), Ctx)
        ->  format(string(What), "~w (~w, and no single action of the robot changes that)", [What0, Blocked])
        ;   format(string(What), "~w (~w)", [What0, Blocked])
        )
    ;   What = What0
    ),
    (   Exo == noOp
    ->  format(string(Message), "after the step ~w, and ~w", [What, Reason])
    ;   program_writeq(Exo, ExoText),
        format(string(Message), "after the exogenous program ~w ~w, and ~w", [ExoText, What, Reason])
    ).

%   Why a recovery found no plan: bound(N) or budget(nodes|seconds, Limit).
unrecoverable_reason(bound(N), Reason) :-
    (   N =:= 1 -> Actions = action ; Actions = actions ),
    format(string(Reason), "no recovery plan of at most ~d ~w repairs it", [N, Actions]).
unrecoverable_reason(budget(nodes, Limit), Reason) :-
    format(string(Reason), "the recovery search stopped at its node budget of ~d situations tested before finding a plan",
           [Limit]).
unrecoverable_reason(budget(seconds, Limit), Reason) :-
    format(string(Reason), "the recovery search stopped at its time budget of ~w s before finding a plan", [Limit]).

exogenous_actions(Outcome, S, Actions, Ctx) :-
    (   outcome_situation(Outcome, S1)
    ->  situation_actions(S, Before, Ctx),
        situation_actions(S1, After, Ctx),
        append(Before, Actions, After)
    ;   Actions = []
    ).

outcome_situation(irrelevant(S1), S1).
outcome_situation(recovered(S1, _, _, _), S1).
outcome_situation(unrecoverable(S1, _), S1).

golem_situation_actions(S, Ctx, Actions) :-
    situation_actions(S, Actions, Ctx).

golem_situation_recent(S, Limit, Ctx, Recent, Length) :-
    situation_recent(S, Limit, Recent, Length, Ctx).

%!  golem_situation_texts(+S, +Limit, +Ctx, -Texts, -Earlier) is det.
%
%   Texts are the last Limit actions of S (all for Limit 0), oldest
%   first, as writeq writes them; Earlier is how many come before them.
golem_situation_texts(S, Limit, Ctx, Texts, Earlier) :-
    situation_recent_limited(S, Limit, Ctx, Recent, Earlier),
    maplist(action_writeq, Recent, Texts).

action_writeq(A, Text) :-
    bounded_writeq(A, Text).

%!  golem_situation_text(+S, +Limit, +Ctx, -Text) is det.
%
%   S in the paper's form, do(A, S) down to s0, of its last Limit actions
%   (all for Limit 0); "[N earlier actions]" stands for s0 when there are
%   more.  Built as text, so a history of any length prints.
golem_situation_text(S, Limit, Ctx, Text) :-
    situation_recent_limited(S, Limit, Ctx, Recent, Earlier),
    (   Earlier =:= 0
    ->  Innermost = "s0"
    ;   format(string(Innermost), "[~d earlier actions]", [Earlier])
    ),
    reverse(Recent, Newest),
    maplist(do_opening, Newest, Openings),
    length(Recent, Count),
    length(Closings, Count),
    maplist(=(")"), Closings),
    append([Openings, [Innermost], Closings], Parts),
    atomics_to_string(Parts, Text).

do_opening(A, Text) :-
    max_term_depth(Limit),
    format(string(Text), "do(~W,", [A, [quoted(true), priority(999), max_depth(Limit)]]).

situation_recent_limited(S, 0, Ctx, Recent, 0) :- !,
    situation_actions(S, Recent, Ctx).
situation_recent_limited(S, Limit, Ctx, Recent, Earlier) :-
    situation_recent(S, Limit, Recent, Length, Ctx),
    length(Recent, Count),
    Earlier is Length - Count.

golem_situation_term(S, Ctx, Term) :-
    situation_term(S, Term, Ctx).

golem_program_text(Prog, String) :-
    program_text(Prog, String).

golem_program_writeq(Prog, String) :-
    program_writeq(Prog, String).

%!  golem_error_message(+Exception, -String) is det.
%
%   The message a user reads for Exception.
golem_error_message(error(golem_error(_, Message), _), String) :- !,
    format(string(String), "~w", [Message]).
golem_error_message(E, String) :-
    (   catch(phrase('$messages':translate_message(E), Lines), _, fail)
    ->  with_output_to(string(String0), print_message_lines(current_output, '', Lines)),
        split_string(String0, "", "\n ", [String])
    ;   format(string(String), "~q", [E])
    ).

%!  golem_error_info(+Exception, -Kind, -File, -Line, -Message) is det.
%
%   Kind is load (File and Line say where), program (a program that does
%   not fit its domain, or cannot be read), or prolog (anything else).
golem_error_info(E, Kind, File, Line, Message) :-
    error_kind(E, Kind, File, Line),
    golem_error_message(E, Message).

error_kind(error(golem_error(load(File, Line), _), _), load, File, Line) :- !.
error_kind(error(golem_error(program, _), _), program, '', 0) :- !.
error_kind(error(golem_error(syntax, _), _), program, '', 0) :- !.
error_kind(error(golem_error(budget, _), _), budget, '', 0) :- !.
error_kind(error(golem_error(floundering, _), _), program, '', 0) :- !.
error_kind(error(golem_error(interrupted, _), _), interrupted, '', 0) :- !.
error_kind(_, prolog, '', 0).

%!  golem_holds_text(+Text, +S, +Ctx) is semidet.
%
%   The condition written in Text holds in S.
golem_holds_text(Text, S, Ctx) :-
    ctx_domain(Ctx, Domain),
    read_condition_text(Text, Domain, Cond),
    once(holds(Cond, S, Ctx)).

%!  golem_sequence_programs(+Programs, -Prog) is det.
golem_sequence_programs(Programs, Prog) :-
    sequence_program(Programs, Prog).

%!  golem_possible_actions(+S, +Role, +Ctx, -Actions) is det.
%
%   The ground actions of Role (robot or exogenous) possible in S, in
%   the domain's order, each once.
golem_possible_actions(S, Role, Ctx, Actions) :-
    ctx_domain(Ctx, Domain),
    findall(A, ( domain_action(Domain, Role, A), ground(A), possible(A, S, Ctx) ), Actions0),
    list_to_set(Actions0, Actions).

%!  golem_successor(+S, +Action, +Ctx, -S1) is semidet.
%
%   S1 = do(Action, S), when Action is possible in S.
golem_successor(S, A, Ctx, S1) :-
    once(possible(A, S, Ctx)),
    successor(A, S, S1, Ctx).

%!  golem_primitive_fluents(+Module, -Fluents) is det.
%
%   The domain's primitive fluents as Name/Arity (without the situation).
golem_primitive_fluents(Module, Fluents) :-
    findall(Name/Arity, ( clause(Module:fluent(P), true), functor(P, Name, Arity) ), Fluents0),
    list_to_set(Fluents0, Fluents).

%!  golem_read_atoms(+Texts, +Module, -Atoms) is det.
%
%   Reads ground fluent atoms (sensed values) written as text.
golem_read_atoms(Texts, Module, Atoms) :-
    maplist(read_fluent_atom(Module), Texts, Atoms).

read_fluent_atom(Module, Text, Atom) :-
    read_condition_text(Text, Module, Atom),
    (   ground(Atom), is_fluent(Module, Atom)
    ->  true
    ;   format(string(Msg), "~w is not a ground atom of a fluent", [Text]),
        throw(error(golem_error(program, Msg), _))
    ).

%!  golem_discrepancies(+S, +Sensed, +Observed, +Ctx, -Prog) is det.
%
%   Prog is the exogenous program of fictitious actions that explains the
%   difference between the model in S and the Sensed atoms on the
%   Observed fluents (noOp when they agree).
golem_discrepancies(S, Sensed, Observed, Ctx, Prog) :-
    discrepancy_actions(S, Sensed, Observed, Actions, Ctx),
    sequence_program(Actions, Prog).

%!  golem_fluent_atoms(+Name, +Arity, +S, +Ctx, -Atoms) is det.
%
%   The atoms of fluent Name/Arity true in S, in the axioms' order.
golem_fluent_atoms(Name, Arity, S, Ctx, Atoms) :-
    functor(Pattern, Name, Arity),
    findall(Pattern, holds(Pattern, S, Ctx), Atoms).

%!  golem_world_atoms(+S, +Ctx, -Atoms) is det.
%
%   The world in S: the true atoms of every primitive fluent, fluent by
%   fluent in declaration order, each fluent's in its axioms' order.
%   Within the context's inference budget, as the monitor's own queries
%   are: a trace must not hang on a fluent whose axiom loops.
golem_world_atoms(S, Ctx, Atoms) :-
    ctx_domain(Ctx, D),
    ctx_budget(Ctx, budget(_, _, Inferences)),
    golem_primitive_fluents(D, Fluents),
    call_with_inference_limit(
        findall(Pattern,
                ( member(Name/Arity, Fluents),
                  functor(Pattern, Name, Arity),
                  holds(Pattern, S, Ctx) ),
                Atoms0),
        Inferences, Result),
    (   Result == inference_limit_exceeded
    ->  format(string(Message), "the world's fluents did not answer within the inference budget of ~d (does an axiom loop?)",
               [Inferences]),
        throw(error(golem_error(budget, Message), _))
    ;   Atoms = Atoms0
    ).

%!  golem_native_problem(+Module, -Problem) is semidet.
%
%   Why the native evaluator cannot run Module; fails when it can.
golem_native_problem(Module, Problem) :-
    progression_problem(Module, Problem).

%!  golem_garbage_collect_atoms is det.
%
%   Reclaims unreferenced atoms, and with them native situations nothing
%   holds (for golem::native_store_statistics()).
golem_garbage_collect_atoms :-
    garbage_collect_atoms.

%!  golem_verify(+Prog, +Options, +Ctx, -Report) is det.
%
%   golem verify (golem_verify:verify/4) of Prog under the monitor of
%   Ctx.  Options as verify/4's, with post, pre and exo_actions given as
%   text (post "": the program's final test; pre "": true; exo_actions
%   "": every declared exogenous action).  Report is a dict:
%     - answer: holds, fails or unknown
%     - message: the one-line answer for the user
%     - configurations, disturbances, worlds, final, stuck,
%       unrecoverable, cut, depth: what the search met (verify/4)
%     - exogenous: the counterexample's exogenous programs, one per
%       monitor call up to the failing one, as writeq writes them ([]
%       unless fails)
%     - step: the step after which it fails (0 unless fails)
%     - budget: configurations, seconds or check when unknown, else none
golem_verify(Prog, Options0, Ctx, Report) :-
    ctx_domain(Ctx, Domain),
    option(post(PostText), Options0, ""),
    option(pre(PreText), Options0, ""),
    option(exo_actions(PatternText), Options0, ""),
    naming_input("the postcondition P", verify_post(PostText, Prog, Domain, Post)),
    (   PreText == ""
    ->  Pre = true
    ;   naming_input("the condition Q", read_condition_text(PreText, Domain, Pre))
    ),
    (   PatternText == ""
    ->  Patterns = all
    ;   naming_input("the exogenous actions to try", read_action_patterns(PatternText, Domain, Patterns))
    ),
    exclude(text_option, Options0, Options1),
    verify(Prog, [post(Post), pre(Pre), exo_actions(Patterns)|Options1], Answer, Ctx),
    option(property(Property), Options1, strong),
    verify_report(Answer, Property, Post, Report).

%   Goal reads one input; its errors say which.
naming_input(What, Goal) :-
    catch(Goal, error(golem_error(Kind, Message0), Context),
          ( format(string(Message), "~w: ~w", [What, Message0]),
            throw(error(golem_error(Kind, Message), Context)) )).

text_option(post(_)).
text_option(pre(_)).
text_option(exo_actions(_)).

verify_post("", Prog, Domain, Post) :- !,
    (   final_test(Prog, Domain, Post0)
    ->  Post = Post0
    ;   throw(error(golem_error(usage, "the program does not end in a test ?(Goal): say what must hold at its end (golem verify --post)"), _))
    ).
verify_post(Text, _, Domain, Post) :-
    read_condition_text(Text, Domain, Post).

verify_report(Answer, Property, Post, Report) :-
    answer_parts(Answer, Name, Stats, Exos, Step, Budget),
    maplist(program_writeq, Exos, ExoTexts),
    verify_message(Answer, Property, Post, Message),
    Report = Stats.put(_{answer: Name, message: Message, exogenous: ExoTexts, step: Step, budget: Budget}).

answer_parts(holds(Stats), holds, Stats, [], 0, none).
answer_parts(fails(counterexample(Exos, Step, _, _), Stats), fails, Stats, Exos, Step, none).
answer_parts(unknown(Budget, Stats), unknown, Stats, [], 0, Which) :-
    functor(Budget, Which, _).

property_name(weak, "weak termination and correctness").
property_name(strong, "strong termination and correctness").
property_name(even_stronger, "even stronger termination and correctness").
property_name(system, "the property of the monitored system (every terminating run ends where P holds)").

verify_message(holds(Stats), Property, Post, Message) :-
    property_name(Property, Name),
    program_writeq(Post, PostText),
    format(string(Message),
           "holds within the bounds: ~w, P = ~w (~D configurations, ~D disturbances, ~D distinct worlds)",
           [Name, PostText, Stats.configurations, Stats.disturbances, Stats.worlds]).
verify_message(unknown(Budget, Stats), Property, _, Message) :-
    property_name(Property, Name),
    budget_text(Budget, BudgetText),
    format(string(Message), "unknown: ~w was not settled: ~w (after ~D configurations)",
           [Name, BudgetText, Stats.configurations]).
verify_message(fails(counterexample(Exos, Step, Did, Why), _), Property, Post, Message) :-
    property_name(Property, Name),
    program_writeq(Post, PostText),
    exclude(==(noOp), Exos, Disturbances),
    length(Disturbances, K),
    (   K == 1 -> Plural = "" ; Plural = "s" ),
    call_text(Did, Step, Exos, CallText),
    did_text(Did, DidText),
    why_text(Why, PostText, WhyText),
    format(string(Message), "fails: ~w, P = ~w, with ~d disturbance~w: ~w~w ~w",
           [Name, PostText, K, Plural, CallText, DidText, WhyText]).

call_text(terminated, Step, _, Text) :- !,
    format(string(Text), "the run terminates after step ~d and", [Step]).
call_text(_, Step, Exos, Text) :-
    last(Exos, Exo),
    (   Exo == noOp
    ->  format(string(Text), "after step ~d, with nothing exogenous happening, ", [Step])
    ;   program_writeq(Exo, ExoText),
        format(string(Text), "after step ~d the exogenous program ~w happens, ", [Step, ExoText])
    ).

did_text(kept, "the monitor keeps the program, and").
did_text(irrelevant, "the monitor finds it irrelevant and keeps the program, and").
did_text(recovered(Plan), Text) :-
    sequence_program(Plan, PlanProg),
    program_writeq(PlanProg, PlanText),
    format(string(Text), "the monitor recovers with the plan ~w, and", [PlanText]).
did_text(unrecoverable, "the monitor finds no recovery plan").
did_text(terminated, "").

why_text(no_program(Why), _, Text) :-
    unrecoverable_reason(Why, Reason),
    format(string(Text), "so gives no program to resume with: ~w", [Reason]).
why_text(no_execution, Post, Text) :-
    format(string(Text), "the program it resumes with has no off-line execution ending where ~w holds", [Post]).
why_text(bad_execution(Actions), Post, Text) :-
    (   Actions == []
    ->  ActionsText = "the one that does no action"
    ;   sequence_program(Actions, Prog),
        program_writeq(Prog, ActionsText)
    ),
    format(string(Text), "the program it resumes with has an off-line execution ending where ~w does not hold: ~w",
           [Post, ActionsText]).
why_text(bad_end, Post, Text) :-
    format(string(Text), "ends where ~w does not hold", [Post]).

budget_text(configurations(N), Text) :-
    format(string(Text), "the search stopped at its budget of ~D configurations", [N]).
budget_text(seconds(T), Text) :-
    format(string(Text), "the search stopped at its budget of ~w s", [T]).
budget_text(check(Message), Message).
