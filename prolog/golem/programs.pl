/*  golem_programs: Golog programs as data: reading, checking, printing.

    The program constructs are those of golem_constructs' table (Section
    2.1's nil, ?(C), P1 : P2, P1 | P2, pi(V, P), star(P), Golog's
    if/while, ConGolog's concurrency and interrupts, and IndiGolog's
    search), besides actions and procedure calls; conditions are those
    of golem_conditions.  A program from
    outside (command line, exogenous input, a procedure body) is checked
    against its domain before anything runs: every action is an action
    of the domain, every call a procedure of it, and every condition
    atom a fluent, a predicate the domain file defines, or a side-effect
    free comparison.  So programs cannot run arbitrary Prolog code.
    Programs are printed in the paper's layout by program_text/2.
*/
:- module(golem_programs,
          [ read_program_text/4,      % +Text, +Domain, +Role, -Prog
            read_condition_text/3,    % +Text, +Domain, -Cond
            read_action_patterns/3,   % +Text, +Domain, -Patterns
            check_program/3,          % +Prog, +Domain, +Role
            check_condition/2,        % +Cond, +Domain
            program_text/2,           % +Prog, -String
            program_writeq/2,         % +Prog, -String
            domain_action/3,          % +Domain, +Role, ?Action
            sequence_program/2        % +Programs, -Prog
          ]).

:- use_module(syntax).
:- use_module(declarations, [declaration/2, check_inferences/1]).
:- use_module(conditions).
:- use_module(constructs).
:- use_module(input_limits).
:- use_module(observation, [sensed_action/1]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(occurs), [sub_term/2]).
:- use_module(library(apply)).

%!  read_program_text(+Text, +Domain, +Role, -Prog) is det.
%
%   Prog is the program written in Text (one term, with or without a
%   final full stop), read with the domain's operators and checked by
%   check_program/3 for Role (robot or exogenous).  An exogenous Text
%   may also be noOp.  Throws error(golem_error(syntax, Msg), _) or
%   error(golem_error(program, Msg), _).
read_program_text(Text, Domain, Role, Prog) :-
    text_to_string(Text, String0),
    trimmed(String0, String),                   % the inside as written: quoted atoms keep their spaces
    (   String == ""
    ->  golem_throw(syntax, "empty program")
    ;   true
    ),
    with_full_stop(String, Clause),
    read_single_term(Clause, Domain, Prog, Names),
    (   Role == exogenous
    ->  check_exogenous_ground(Prog, Names)
    ;   true
    ),
    check_program(Prog, Domain, Role).

%   An exogenous program says what the world did: a variable in it would
%   be run as the first value that fits, which is not what happened.
check_exogenous_ground(Prog, Names) :-
    (   member(Name = Var, Names),
        var(Var)
    ->  format(string(Msg), "the exogenous program has the variable ~w: it says what the world did, so name the objects (a line such as close_door(o2))",
               [Name]),
        golem_throw(program, Msg)
    ;   term_variables(Prog, [_|_])
    ->  golem_throw(program, "the exogenous program has an anonymous variable _: it says what the world did, so name the objects")
    ;   true
    ).

%!  read_condition_text(+Text, +Domain, -Cond) is det.
%
%   Cond is the condition written in Text, checked by check_condition/2.
read_condition_text(Text, Domain, Cond) :-
    text_to_string(Text, String0),
    trimmed(String0, String),
    with_full_stop(String, Clause),
    read_single_term(Clause, Domain, Cond, _),
    check_condition(Cond, Domain).

%!  read_action_patterns(+Text, +Domain, -Patterns) is det.
%
%   Patterns are the exogenous actions written in Text, separated by
%   commas (move(_, m1), moveToTable(n)); each must be an instance of a
%   declared exogenous action.
read_action_patterns(Text, Domain, Patterns) :-
    text_to_string(Text, String0),
    trimmed(String0, String),
    format(string(Clause), "[~w]\n.", [String]),
    read_single_term(Clause, Domain, Patterns, _),
    (   is_list(Patterns), Patterns \== []
    ->  true
    ;   golem_throw(syntax, "exogenous actions are written as terms separated by commas")
    ),
    forall(member(Pattern, Patterns),
           (   callable(Pattern),
               \+ \+ domain_action(Domain, exogenous, Pattern)
           ->  true
           ;   format(string(Msg), "~q is not an exogenous action of the domain", [Pattern]),
               golem_throw(program, Msg)
           )).

trimmed(String0, String) :-
    split_string(String0, "", " \t\r\n", [String]).

with_full_stop(String, Clause) :-
    (   sub_string(String, _, 1, 0, "."),
        \+ sub_string(String, _, 2, 0, "..")
    ->  Clause = String
    ;   string_concat(String, "\n.", Clause)     % on a line of its own: after a % comment too
    ).

read_single_term(Clause, Domain, Term, Names) :-
    (   text_nesting_problem(Clause, Nesting)
    ->  golem_throw(syntax, Nesting)
    ;   true
    ),
    setup_call_cleanup(
        open_string(Clause, Stream),
        catch(( read_term(Stream, Term, [module(Domain), syntax_errors(error), variable_names(Names)]),
                read_term(Stream, Next, [module(Domain), syntax_errors(error)])
              ),
              error(syntax_error(What), Where),
              syntax_failure(What, Where)),
        close(Stream)),
    (   Next == end_of_file
    ->  true
    ;   golem_throw(syntax, "more than one term (a program is one term)")
    ),
    (   term_depth_problem(Term, Deep)
    ->  golem_throw(syntax, Deep)
    ;   true
    ).

syntax_failure(What, Where) :-
    phrase('$messages':translate_message(error(syntax_error(What), _)), Lines),
    lines_text(Lines, Detail),
    (   Where = stream(_, _, LinePos, _)
    ->  Column is LinePos + 1,
        format(string(Msg), "~w (column ~d)", [Detail, Column])
    ;   Msg = Detail
    ),
    golem_throw(syntax, Msg).

lines_text(Lines, Text) :-
    with_output_to(string(Text0), print_message_lines(current_output, '', Lines)),
    normalize_space(string(Text), Text0).

%!  check_program(+Prog, +Domain, +Role) is det.
%
%   Prog uses only program constructs, conditions as check_condition/2
%   accepts, and, for Role robot, the domain's primitive actions and
%   procedures; for Role exogenous, its exogenous actions (or Prog is
%   noOp: nothing happened).  Throws error(golem_error(program, Msg), _)
%   naming the first offence.
check_program(Prog, Domain, Role) :-
    must_be(oneof([robot, exogenous]), Role),
    (   \+ acyclic_term(Prog)                   % built by a rule: checking it would never end
    ->  golem_throw(program, "the program is a cyclic term (a rule built it from itself)")
    ;   Role == exogenous, Prog == noOp
    ->  true
    ;   check_program(Prog, Domain, Role, [])
    ).

check_program(Prog, _, _, _) :-
    var(Prog),
    !,
    golem_throw(program, "a program is an unbound variable").
check_program(Prog, _, _, Names) :-          % an action a test binds (Reiter's
    member(Name, Names), Name == Prog,         % pi(a, ?(primitive_action(a)) : a))
    !.
check_program(Prog, Domain, Role, Names) :-
    program_construct(Prog),
    !,
    check_construct(Prog, Domain, Role, Names).
check_program(Prog, Domain, Role, Names) :-
    check_call_or_action(Prog, Domain, Role, Names).

%   Each argument as the construct table (golem_constructs) says: a
%   program, a condition, or a binder whose name the arguments after it
%   may use.
check_construct(Prog, _, _, _) :-
    internal_construct(Prog),
    !,
    functor(Prog, Name, Arity),
    format(string(Msg), "~q/~d is golem's own construct, not one a program may use", [Name, Arity]),
    golem_throw(program, Msg).
check_construct(Prog, Domain, Role, Names) :-
    construct(Prog, Kinds),
    Prog =.. [Construct|Args],
    check_arguments(Kinds, Args, Construct, Domain, Role, Names).

check_arguments([], [], _, _, _, _).
check_arguments([Kind|Kinds], [Arg|Args], Construct, Domain, Role, Names) :-
    check_argument(Kind, Arg, Construct, Domain, Role, Names, Names1),
    check_arguments(Kinds, Args, Construct, Domain, Role, Names1).

check_argument(program, P, _, Domain, Role, Names, Names) :-
    check_program(P, Domain, Role, Names).
check_argument(programs, Ps, Construct, Domain, Role, Names, Names) :-
    (   is_list(Ps)
    ->  forall(member(P, Ps), check_program(P, Domain, Role, Names))
    ;   format(string(Msg), "~w needs a list of programs, not ~q", [Construct, Ps]),
        golem_throw(program, Msg)
    ).
check_argument(condition, C, _, Domain, _, Names, Names) :-
    check_condition(C, Domain, Names),
    check_not_floundering(C).
check_argument(binder, V, Construct, _, _, Names, [V|Names]) :-
    check_binder(Construct, V).
check_argument(name, _, _, _, _, Names, Names).
check_argument(value, _, _, _, _, Names, Names).

check_binder(Construct, V) :-
    (   ( var(V) ; atom(V) )
    ->  true
    ;   format(string(Msg), "~w needs a variable name (an atom or variable), not ~q",
               [Construct, V]),
        golem_throw(program, Msg)
    ).

check_call_or_action(Prog, Domain, Role, Names) :-
    (   \+ callable(Prog)
    ->  format(string(Msg), "~q is not a program", [Prog]),
        golem_throw(program, Msg)
    ;   Role == exogenous, sensed_action(Prog)
    ->  check_sensed_action(Prog, Domain)
    ;   Role == robot, is_procedure(Domain, Prog)
    ->  true
    ;   declared_action(Prog, Domain, Role, Names)
    ->  true
    ;   unknown_action_message(Prog, Domain, Role, Msg),
        golem_throw(program, Msg)
    ).

%   Prog is an instance of one of the domain's actions for Role, for some
%   values of its variables and of the names the binders around it
%   introduce (pi(b1, ... move(b1, b0))), binding nothing: a procedure's
%   parameters stay open.
declared_action(Prog, Domain, Role, Names) :-
    Prog =.. [Functor|Args],
    maplist(unbound_if_named(Names), Args, Open),
    Pattern =.. [Functor|Open],
    \+ \+ domain_action(Domain, Role, Pattern).

unbound_if_named(Names, Arg, Open) :-
    (   sub_term(Sub, Arg),
        member(Name, Names),
        Sub == Name
    ->  true                                    % Open stays unbound
    ;   Open = Arg
    ).

%   sensed(Atom, Value) (footnote 7): Atom a ground atom of a primitive
%   fluent, Value true or false.
check_sensed_action(sensed(Atom, Value), Domain) :-
    (   ground(Atom), callable(Atom),
        functor(Atom, Name, Arity), functor(Pattern, Name, Arity),
        Domain:fluent(Pattern)
    ->  true
    ;   format(string(Msg), "sensed/2 needs a ground atom of a primitive fluent, not ~q", [Atom]),
        golem_throw(program, Msg)
    ),
    (   memberchk(Value, [true, false])
    ->  true
    ;   format(string(Msg2), "sensed/2 needs the value true or false, not ~q", [Value]),
        golem_throw(program, Msg2)
    ).

unknown_action_message(Prog, Domain, Role, Msg) :-
    functor(Prog, Name, Arity),
    role_noun(Role, Noun),
    role_actions(Role, Domain, _:Declaration),
    (   notation_hint(Prog, Hint)
    ->  format(string(Msg), "~q is not a program: ~w", [Prog, Hint])
    ;   functor(Pattern, Name, Arity),
        \+ \+ domain_action(Domain, Role, Pattern)
    ->  role_actions_noun(Role, Actions),
        format(string(Msg), "~q is not one of the domain's ~w: ~w(~q) does not hold (~w/~d is declared, for other arguments)",
               [Prog, Actions, Declaration, Prog, Name, Arity])
    ;   similar_arity(Domain, Role, Name, Arity, Known)
    ->  format(string(Msg), "~w ~q has the wrong number of arguments (~d); the domain declares ~w",
               [Noun, Name, Arity, Known])
    ;   Role == robot
    ->  format(string(Msg), "unknown action or procedure: ~q (the domain declares no primitive action or procedure ~w/~d)",
               [Prog, Name, Arity])
    ;   format(string(Msg), "unknown exogenous action: ~q (the domain declares no exogenous action ~w/~d)",
               [Prog, Name, Arity])
    ).

role_noun(robot, "action or procedure").
role_noun(exogenous, "exogenous action").

role_actions_noun(robot, "primitive actions").
role_actions_noun(exogenous, "exogenous actions").

%!  notation_hint(+Term, -Hint) is semidet.
%
%   What to write instead of another notation for a program or condition
%   (Prolog's, or Reiter's book's).
notation_hint((_, _), "golem writes a sequence as P1 : P2, as the paper's listing does (',' is no construct)").
notation_hint((_ ; _), "golem writes a sequence as P1 : P2 and a choice as P1 | P2 (';' is no construct)").
notation_hint((_ -> _), "golem writes a conditional as if(C, P1, P2)").
notation_hint(?(_, _), "a test has one condition: write a conjunction as ?(C1 & C2)").

%!  condition_hint(+Atom, -Hint) is semidet.
condition_hint(\+ _, "write negation as neg(C)").
condition_hint(not(_), "write negation as neg(C)").
condition_hint((_, _), "write conjunction as C1 & C2").
condition_hint((_ ; _), "write disjunction as C1 v C2").

similar_arity(Domain, Role, Name, Arity, Known) :-
    findall(Spec,
            ( between(0, 8, A), A =\= Arity,
              functor(P, Name, A),
              once(( domain_action(Domain, Role, P)
                   ; Role == robot, is_procedure(Domain, P)
                   )),
              format(atom(Spec), "~w/~d", [Name, A])
            ),
            Found),
    Found \== [],
    atomic_list_concat(Found, ', ', Known).

%!  is_procedure(+Domain, +Call) is semidet.
%
%   Domain defines a procedure with the name and arity of Call.  Its
%   clauses are looked at, not run: a procedure may be a rule whose body
%   needs its arguments bound.
is_procedure(Domain, Call) :-
    functor(Call, Name, Arity),
    functor(Head, Name, Arity),
    \+ \+ clause(Domain:proc(Head, _), _).

%!  domain_action(+Domain, +Role, ?Action) is nondet.
%
%   Action is a primitive action (Role robot) or an exogenous action
%   (Role exogenous) of Domain.  A ground Action is accepted when the
%   declaration holds of it (close_door(o9) is refused where o9 is no
%   office); one that does not answer within the check budget is taken as
%   holding.  Exogenous actions default to the primitive actions when the
%   domain declares none.
domain_action(Domain, Role, Action) :-
    role_actions(Role, Domain, Generator),
    (   ground(Action)
    ->  declared_instance(Generator, Action)
    ;   call(Generator, Action)
    ).

%   The declaration holds of the ground Action; one that does not answer
%   within the check budget is taken as holding (it is the domain's to
%   say, and a run asks Poss anyway).
declared_instance(Generator, Action) :-
    check_inferences(Limit),
    call_with_inference_limit(\+ \+ call(Generator, Action), Limit, _).

role_actions(robot, Domain, Domain:primitive_action).
role_actions(exogenous, Domain, Generator) :-
    (   current_predicate(Domain:exogenous_action/1),  % asks no autoloader
        predicate_property(Domain:exogenous_action(_), number_of_clauses(N)),
        N > 0
    ->  Generator = Domain:exogenous_action
    ;   Generator = Domain:primitive_action
    ).

%!  sequence_program(+Programs, -Prog) is det.
%
%   Prog does Programs one after the other (noOp for none; noOps in
%   Programs are left out).
sequence_program(Programs, Prog) :-
    exclude(==(noOp), Programs, Real),
    (   Real == []
    ->  Prog = noOp
    ;   foldl_sequence(Real, Prog)
    ).

foldl_sequence([P], P) :- !.
foldl_sequence([P|Ps], P : Rest) :-
    foldl_sequence(Ps, Rest).

%!  check_condition(+Cond, +Domain) is det.
%
%   Cond is built from the connectives over atoms that are fluents,
%   defined fluents, predicates the domain defines, or comparisons.
check_condition(Cond, Domain) :-
    check_condition(Cond, Domain, []),
    check_not_floundering(Cond).

%   A negation that would flounder (golem_conditions) is an error before
%   the run, not at the step that asks it.
check_not_floundering(Cond) :-
    (   floundering_negation(Cond, Negation)
    ->  format(string(Msg), "the condition ~q would flounder: ~q is asked before anything binds its variables (bind them first, as some(x, letter(x) & neg(delivered(x))) does)",
               [Cond, Negation]),
        golem_throw(program, Msg)
    ;   true
    ).

check_condition(C, _, _) :-
    var(C),
    !,
    golem_throw(program, "a condition is an unbound variable").
check_condition(C, _, Names) :-
    member(Name, Names), Name == C,
    !,
    format(string(Msg), "the variable ~q is used as a condition", [C]),
    golem_throw(program, Msg).
check_condition(P & Q, Domain, Names) :- !,
    check_condition(P, Domain, Names), check_condition(Q, Domain, Names).
check_condition(P v Q, Domain, Names) :- !,
    check_condition(P, Domain, Names), check_condition(Q, Domain, Names).
check_condition(P => Q, Domain, Names) :- !,
    check_condition(P, Domain, Names), check_condition(Q, Domain, Names).
check_condition(P <=> Q, Domain, Names) :- !,
    check_condition(P, Domain, Names), check_condition(Q, Domain, Names).
check_condition(neg(P), Domain, Names) :- !,
    check_condition(P, Domain, Names).
check_condition(some(V, P), Domain, Names) :- !,
    check_binder(some, V),
    check_condition(P, Domain, [V|Names]).
check_condition(all(V, P), Domain, Names) :- !,
    check_binder(all, V),
    check_condition(P, Domain, [V|Names]).
check_condition(Atom, Domain, _) :-
    check_condition_atom(Atom, Domain).

check_condition_atom(Atom, Domain) :-
    (   \+ callable(Atom)
    ->  format(string(Msg), "~q is not a condition", [Atom]),
        golem_throw(program, Msg)
    ;   Atom = _:_
    ->  format(string(Msg), "~q calls into another module: conditions may use only the domain's fluents and predicates", [Atom]),
        golem_throw(program, Msg)
    ;   is_fluent(Domain, Atom)
    ->  true
    ;   comparison(Atom)
    ->  true
    ;   condition_declaration(Atom)
    ->  true
    ;   domain_predicate(Domain, Atom)
    ->  true
    ;   condition_hint(Atom, Hint)
    ->  format(string(Msg), "~q is not a condition: ~w", [Atom, Hint]),
        golem_throw(program, Msg)
    ;   functor(Atom, Name, Arity),
        format(string(Msg), "unknown condition ~q: ~w/~d is not a fluent or a predicate of the domain",
               [Atom, Name, Arity]),
        golem_throw(program, Msg)
    ).

%!  comparison(+Atom) is semidet.
%
%   Atom is one of the side-effect free built-ins allowed in conditions:
%   the comparisons, arithmetic (is/2), list membership and between/3,
%   as Golog programs in Reiter's book use them in tests
%   (?(m1 is M + 1), ?(member(x, L))).
comparison(Atom) :-
    functor(Atom, Name, Arity),
    comparison(Name, Arity).

comparison(true, 0).
comparison(false, 0).
comparison(fail, 0).
comparison((=), 2).
comparison((\=), 2).
comparison((==), 2).
comparison((\==), 2).
comparison((@<), 2).
comparison((@>), 2).
comparison((@=<), 2).
comparison((@>=), 2).
comparison((<), 2).
comparison((>), 2).
comparison((=<), 2).
comparison((>=), 2).
comparison((=:=), 2).
comparison((=\=), 2).
comparison(is, 2).
comparison(member, 2).
comparison(memberchk, 2).
comparison(between, 3).

%!  condition_declaration(+Atom) is semidet.
%
%   The declarations that a condition may ask, as "any primitive action"
%   does in ?(primitive_action(a)) : a.
condition_declaration(Atom) :-
    functor(Atom, Name, Arity),
    memberchk(Name/Arity, [primitive_action/1, exogenous_action/1]).

%!  domain_predicate(+Domain, +Atom) is semidet.
%
%   The domain file itself defines Atom's predicate (not a library or
%   built-in predicate, and not one of golem's declarations).
domain_predicate(Domain, Atom) :-
    functor(Atom, Name, Arity),
    functor(Head, Name, Arity),
    \+ declaration(Name, Arity),
    predicate_property(Domain:Head, defined),
    \+ predicate_property(Domain:Head, imported_from(_)),
    \+ predicate_property(Domain:Head, built_in),
    predicate_property(Domain:Head, implementation_module(Domain)).

%!  program_writeq(+Prog, -String) is det.
%
%   Prog as writeq writes it (the JSONL trace's form), with each pi
%   variable used as a program written as what it stands for.
program_writeq(Prog, String) :-
    without_program_variables(Prog, Plain),
    bounded_writeq(Plain, String).

without_program_variables(T, T1) :-
    (   var(T)
    ->  T1 = T
    ;   T = '$program_variable'(_, Value)
    ->  T1 = Value
    ;   compound(T)
    ->  compound_name_arguments(T, F, Args),
        maplist(without_program_variables, Args, Args1),
        compound_name_arguments(T1, F, Args1)
    ;   T1 = T
    ).

%!  program_text(+Prog, -String) is det.
%
%   Prog written as the paper's trace writes it: sequence and choice
%   with spaces around ':' and '|', everything else as writeq writes it.
program_text(Prog, String) :-
    with_output_to(string(String), write_program(Prog, 1200)).

write_program(P, _) :-
    var(P),
    !,
    writeq(P).
write_program('$program_variable'(_, A), Max) :- !,
    write_program(A, Max).
write_program(P1 : P2, Max) :- !,
    write_infix(P1, ' : ', P2, 600, Max).
write_program(P1 | P2, Max) :- !,
    write_infix(P1, ' | ', P2, 1105, Max).
write_program(P, _) :-                          % any other construct, from the table
    compound(P),
    construct(P, Kinds),
    !,
    P =.. [Name|Args],
    writeq(Name), write('('),
    write_arguments(Kinds, Args),
    write(')').
write_program(P, Max) :-
    max_term_depth(Limit),
    write_term(P, [quoted(true), priority(Max), max_depth(Limit)]).

write_arguments([Kind|Kinds], [Arg|Args]) :-
    write_argument(Kind, Arg),
    (   Args == []
    ->  true
    ;   write(','),
        write_arguments(Kinds, Args)
    ).

write_argument(program, P) :- !,
    write_program(P, 999).
write_argument(programs, Ps) :-
    is_list(Ps),
    !,
    write('['),
    write_program_list(Ps),
    write(']').
write_argument(_, T) :-
    max_term_depth(Limit),
    write_term(T, [quoted(true), priority(999), max_depth(Limit)]).

write_program_list([]).
write_program_list([P|Ps]) :-
    write_program(P, 999),
    (   Ps == []
    ->  true
    ;   write(', '),
        write_program_list(Ps)
    ).

% Both operators are xfy: the left operand binds tighter than the
% operator, the right one may be the same operator.
write_infix(Left, Op, Right, Priority, Max) :-
    (   Priority > Max
    ->  write('('), write_infix(Left, Op, Right, Priority, Priority), write(')')
    ;   LeftMax is Priority - 1,
        write_program(Left, LeftMax),
        write(Op),
        write_program(Right, Priority)
    ).

%!  golem_throw(+Kind, +Message) is det.
golem_throw(Kind, Message) :-
    throw(error(golem_error(Kind, Message), _)).
