/*  golem_embedding: what the C++ runtime calls (DESIGN.md, "One
    monitored step").

    The C++ side drives a monitored execution one TransEM step at a
    time, because between the Trans step and the monitor it performs the
    action in the world and asks its exogenous source what happened.
    golem_step/4 is the committed Trans step of the on-line interpreter
    (brave or cautious), golem_monitor/5 the monitor for a given
    exogenous program; together they are transEM/5 of golem_monitor.
    Results are tagged terms that the C++ side maps to enums.
*/
:- module(golem_embedding,
          [ golem_load_domain/3,      % +File, +Module, -Warnings
            golem_read_program/4,     % +Text, +Module, +Role, -Prog
            golem_check_program/3,    % +Prog, +Module, +Role
            golem_default_program/2,  % +Module, -Prog
            golem_make_context/2,     % +Options, -Ctx
            golem_initial_situation/2,% +Ctx, -S0
            golem_step/6,             % +Prog, +S, +Witness0, -Result, -Witness, +Ctx
            golem_monitor/7,          % +Exo, +Prog, +S, +Witness0, -Result, -Witness, +Ctx
            golem_situation_actions/3,% +S, -Actions, +Ctx
            golem_situation_term/3,   % +S, -Term, +Ctx
            golem_program_text/2,     % +Prog, -String
            golem_program_writeq/2,   % +Prog, -String
            golem_holds_text/3,       % +Text, +S, +Ctx
            golem_error_message/2,    % +Exception, -String
            golem_error_info/5,       % +Exception, -Kind, -File, -Line, -Msg
            golem_sequence_programs/2,% +Programs, -Prog
            golem_possible_actions/4, % +S, +Role, -Actions, +Ctx
            golem_successor/4,        % +S, +Action, -S1, +Ctx
            golem_primitive_fluents/2,% +Module, -Fluents
            golem_read_atoms/3,       % +Texts, +Module, -Atoms
            golem_discrepancies/5,    % +S, +Sensed, +Observed, -Prog, +Ctx
            golem_fluent_atoms/5,     % +Name, +Arity, +S, -Atoms, +Ctx
            golem_native_problem/2    % +Module, -Problem
          ]).

:- use_module(syntax).
:- use_module(context).

% Programs and conditions are written (writeq, traces) with the paper's
% operators wherever they are printed from.
:- initialization(forall(golem_operator(P, T, N), op(P, T, user:N))).
:- use_module(domain).
:- use_module(programs).
:- use_module(evaluator).
:- use_module(conditions).
:- use_module(transitions).
:- use_module(interpreters).
:- use_module(lookahead).
:- use_module(monitor).
:- use_module(observation).
:- use_module(progression).
:- use_module(library(apply)).
:- use_module(library(lists)).

golem_load_domain(File, Module, Warnings) :-
    load_domain(File, Module, Warnings).

golem_read_program(Text, Module, Role, Prog) :-
    read_program_text(Text, Module, Role, Prog).

golem_check_program(Prog, Module, Role) :-
    check_program(Prog, Module, Role).

%!  golem_default_program(+Module, -Prog) is semidet.
golem_default_program(Module, Prog) :-
    once(Module:default_program(Prog)).

golem_make_context(Options, Ctx) :-
    golem_context(Options, Ctx).

golem_initial_situation(Ctx, S0) :-
    initial_situation(S0, Ctx).

%!  golem_step(+Prog, +S, +Witness0, -Result, -Witness, +Ctx) is det.
%
%   Result is final (Prog may terminate in S: the on-line run is over),
%   stuck (no step the interpreter may commit to), or
%   step(Kind, Prog1, S1) with Kind action(A) or test.  Witness0 is what
%   the previous step or monitor left for this one (none at first), and
%   Witness what this step leaves for the next (see golem_lookahead).
golem_step(Prog, S, Witness0, Result, Witness, Ctx) :-
    (   final(Prog, S, Ctx)
    ->  Result = final,
        Witness = none
    ;   online_step(Prog, S, Witness0, Prog1, S1, Witness, Ctx)
    ->  step_kind(S1, S, Kind, Ctx),
        Result = step(Kind, Prog1, S1)
    ;   Result = stuck,
        Witness = none
    ).


step_kind(S1, S, Kind, Ctx) :-
    (   last_action(S1, S, A, Ctx)
    ->  Kind = action(A)
    ;   Kind = test
    ).

%!  golem_monitor(+Exo, +Prog, +S, +Witness0, -Result, -Witness, +Ctx) is det.
%
%   Result is monitored(Outcome, Prog1, S1, ExoActions): the outcome of
%   monitor_exogenous/6, the configuration to resume in (Prog1 and S1
%   unbound when there is none), and the actions Exo performed.  Witness
%   is what the next step may reuse: the step's own (Witness0) when
%   nothing happened, the relevance check's after an irrelevant
%   disturbance, otherwise none.
golem_monitor(Exo, Prog, S, Witness0, monitored(Outcome, Prog1, S1, ExoActions), Witness, Ctx) :-
    monitor_exogenous(Exo, Prog, S, Outcome, Witness1, Ctx),
    (   Outcome == no_exogenous
    ->  Witness = Witness0
    ;   Witness = Witness1
    ),
    exogenous_actions(Outcome, S, ExoActions, Ctx),
    ignore(outcome_configuration(Outcome, Prog, S, Prog1, S1)).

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

golem_situation_actions(S, Actions, Ctx) :-
    situation_actions(S, Actions, Ctx).

golem_situation_term(S, Term, Ctx) :-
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

%!  golem_possible_actions(+S, +Role, -Actions, +Ctx) is det.
%
%   The ground actions of Role (robot or exogenous) possible in S, in
%   the domain's order, each once.
golem_possible_actions(S, Role, Actions, Ctx) :-
    ctx_domain(Ctx, Domain),
    findall(A, ( domain_action(Domain, Role, A), ground(A), possible(A, S, Ctx) ), Actions0),
    list_to_set(Actions0, Actions).

%!  golem_successor(+S, +Action, -S1, +Ctx) is semidet.
%
%   S1 = do(Action, S), when Action is possible in S.
golem_successor(S, A, S1, Ctx) :-
    once(possible(A, S, Ctx)),
    successor(A, S, S1, Ctx).

%!  golem_primitive_fluents(+Module, -Fluents) is det.
%
%   The domain's primitive fluents as Name/Arity (without the situation).
golem_primitive_fluents(Module, Fluents) :-
    findall(Name/Arity, ( Module:fluent(P), functor(P, Name, Arity) ), Fluents0),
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

%!  golem_discrepancies(+S, +Sensed, +Observed, -Prog, +Ctx) is det.
%
%   Prog is the exogenous program of fictitious actions that explains the
%   difference between the model in S and the Sensed atoms on the
%   Observed fluents (noOp when they agree).
golem_discrepancies(S, Sensed, Observed, Prog, Ctx) :-
    discrepancy_actions(S, Sensed, Observed, Actions, Ctx),
    sequence_program(Actions, Prog).

%!  golem_fluent_atoms(+Name, +Arity, +S, -Atoms, +Ctx) is det.
%
%   The atoms of fluent Name/Arity true in S, in the axioms' order.
golem_fluent_atoms(Name, Arity, S, Atoms, Ctx) :-
    functor(Pattern, Name, Arity),
    findall(Pattern, holds(Pattern, S, Ctx), Atoms).

%!  golem_native_problem(+Module, -Problem) is semidet.
%
%   Why the native evaluator cannot run Module; fails when it can.
golem_native_problem(Module, Problem) :-
    progression_problem(Module, Problem).
