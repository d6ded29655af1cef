/*  golem_domain: loading a domain file (Sections 2 and 5.1).

    A domain is a plain Prolog file in the paper's style: primitive
    actions, Poss, successor-state axioms with the situation as last
    argument, the initial situation, procedures (see docs/design.md, "The
    domain file").  It is loaded into a module of its own, so that
    several domains live in one process without seeing each other.
    Unless the domain is trusted, golem_domain_source first reads the file
    as data and refuses what loading or running it could not do safely.
    SWI-Prolog only prints the errors it meets while loading and carries
    on; here they are collected, and the first one, with its file and
    line, becomes an exception.  Loading then checks what golem relies
    on: at least one primitive action, poss/2, clauses for every
    declared fluent, and procedure bodies that use only the domain's
    own actions and procedures.
*/
:- module(golem_domain,
          [ load_domain/3,            % +File, +Module, -Warnings
            load_domain/4,            % +File, +Module, +Options, -Warnings
            prepare_domain/1          % +Module
          ]).

:- use_module(syntax).
:- use_module(programs).
:- use_module(declarations, [declaration/3, check_inferences/1]).
:- use_module(observation).
:- use_module(native, [native_clause/3]).
:- use_module(symmetry, [theory_classes/3]).
:- use_module(situation_patterns).
:- use_module(clause_goals).
:- use_module(domain_source).
:- use_module(procedure_calls).
:- use_module(guards, [procedure_constructs/2]).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(occurs), [sub_term/2]).
:- use_module(library(error)).
:- use_module(library(yall)).

:- thread_local
    scanning/1,                       % scanning(Module) while pre-scanning
    collecting/1,                     % collecting(Module) while loading
    trusted/1,                        % trusted(Module): loading without the domain contract's refusals
    collected/4,                      % collected(Kind, File, Line, Text)
    scanned_fluent/3,                 % scanned_fluent(Module, Name, Arity)
    situation_head/5,                 % situation_head(Module, Name/Arity, initial|successor, File, Line)
    sensing_added/3.                  % sensing_added(Module, Name, Arity)

%!  load_domain(+File, +Module, -Warnings) is det.
%
%   Loads domain File into Module and checks it.  Warnings is a list of
%   warning(File, Line, Text) the loader printed nothing of.  Throws
%   error(golem_error(load(File, Line), Message), _) for the first error.
load_domain(File, Module, Warnings) :-
    load_domain(File, Module, [], Warnings).

%!  load_domain(+File, +Module, +Options, -Warnings) is det.
%
%   As load_domain/3.  Option trusted(true) loads a domain its user
%   trusts without reading it first as data (golem_domain_source): any
%   directive, library and clause, and bodies the sandbox could not prove
%   safe.  The default, trusted(false), is the domain contract.
load_domain(File, Module, Options, Warnings) :-
    must_be(atom, Module),
    option(trusted(Trusted), Options, false),
    must_be(boolean, Trusted),
    readable_domain_file(File, Path),
    declare_golem_operators(Module),
    (   Trusted == true
    ->  true
    ;   setup_call_cleanup(                     % its warnings: the load proper reports them
            asserta(scanning(Module), Ref0),
            vet_domain_source(Path, Module),
            erase(Ref0))
    ),
    scan_fluent_declarations(Path, Module),
    setup_call_cleanup(
        ( asserta(collecting(Module), Ref),
          (   Trusted == true -> asserta(trusted(Module), TrustRef) ; TrustRef = none )
        ),
        catch(load_files(Module:Path, [if(true)]), E, record_exception(Path, E)),
        ( erase(Ref), ( TrustRef == none -> true ; erase(TrustRef) ) )),
    retractall(sensing_added(Module, _, _)),
    findall(error(F, L, T), retract(collected(error, F, L, T)), Errors),
    findall(warning(F, L, T), retract(collected(warning, F, L, T)), LoadWarnings),
    (   Errors = [error(F, L, T)|More]
    ->  unload_file(Path),
        retractall(scanned_fluent(Module, _, _)),
        retractall(situation_head(Module, _, _, _, _)),
        length(More, N),
        errors_message(T, N, Message),
        throw(error(golem_error(load(F, L), Message), _))
    ;   true
    ),
    prepare_domain(Module),
    catch(check_domain(Path, Module), E2, (unload_file(Path), throw(E2))),
    findall(W, procedure_cycle_warning(Module, W), CycleWarnings),
    findall(W, undeclared_fluent_warning(Module, W), FluentWarnings),
    append([LoadWarnings, FluentWarnings, CycleWarnings], Warnings),
    retractall(scanned_fluent(Module, _, _)),
    retractall(situation_head(Module, _, _, _, _)),
    note_static_classes(Module),
    note_history_dependence(Module),
    procedure_constructs(Module, Kinds),
    assertz(Module:'$golem_procedure_constructs'(Kinds)).

note_situation_head(Module, Term) :-
    (   Term = (Head :- _) -> true ; Head = Term ),
    callable(Head),
    functor(Head, Name, Arity),
    Arity > 0,
    \+ declaration(Name/Arity, _, _),
    arg(Arity, Head, Last),
    nonvar(Last),
    (   Last == s0
    ->  Kind = initial
    ;   Last = do(_, _)
    ->  Kind = successor
    ),
    source_location(File, Line),
    assertz(situation_head(Module, Name/Arity, Kind, File, Line)).

%   A predicate with a clause for s0 and one for do(A, S), but no
%   fluent/1 or defined_fluent/1 declaration: a fluent whose declaration
%   was forgotten.  It still means the same under both evaluators (its
%   clauses read either evaluator's situations), but it is no part of the
%   world golem traces and draws, and it makes the recovery search tell
%   worlds apart by their history.
undeclared_fluent_warning(Module, warning(File, Line, Text)) :-
    setof(Name/Arity, F^L^situation_head(Module, Name/Arity, successor, F, L), Predicates),
    member(Name/Arity, Predicates),
    Arity0 is Arity - 1,
    functor(Pattern, Name, Arity0),
    \+ declared_fluent(Module, _, Pattern),
    findall(Line0-File0, situation_head(Module, Name/Arity, initial, File0, Line0), Initials),
    min_member(Line-File, Initials),
    length(Args, Arity0),
    maplist(=('_'), Args),
    atomic_list_concat(Args, ', ', Underscores),
    format(string(Text),
           "~w/~d has clauses for s0 and do(A, S) but is not declared a fluent: declare fluent(~w(~w)) (undeclared, it is missing from the world that traces and reports show, and recovery must tell worlds apart by their history)",
           [Name, Arity, Name, Underscores]).

procedure_cycle_warning(Module, warning(File, Line, Text)) :-
    initial_call_cycle(Module, Head, Cycle),
    functor(Head, Name, Arity),
    (   clause(Module:proc(Head, _), true, Ref) -> clause_location(Ref, File, Line) ; File = unknown, Line = 0 ),
    maplist([N/A, T]>>format(atom(T), "~w/~d", [N, A]), Cycle, Steps),
    atomic_list_concat(Steps, ' -> ', Path),
    format(string(Text),
           "procedure ~w/~d can call itself before any action or test (~w): if it does, Trans never makes a step and the run stops at its inference budget",
           [Name, Arity, Path]).

errors_message(First, 0, First) :- !.
errors_message(First, 1, Message) :- !,
    format(string(Message), "~w (and 1 more error)", [First]).
errors_message(First, N, Message) :-
    format(string(Message), "~w (and ~d more errors)", [First, N]).

%!  scan_fluent_declarations(+Path, +Module) is det.
%
%   Notes the fluent/1 facts of the domain file before it is loaded, so
%   that the clauses of each fluent can be prepared for sensed/2 as they
%   are read (see golem_observation).  Syntax errors are skipped here;
%   the load proper reports them.
scan_fluent_declarations(Path, Module) :-
    retractall(scanned_fluent(Module, _, _)),
    setup_call_cleanup(
        asserta(scanning(Module), Ref),
        scan_file(Path, Module, [Path]),
        erase(Ref)).

scan_file(Path, Module, Seen) :-
    catch(setup_call_cleanup(
              open(Path, read, In),
              scan_terms(In, Path, Module, Seen),
              close(In)),
          _, true).                         % an unreadable include: the load reports it

scan_terms(In, Path, Module, Seen) :-
    catch(read_term(In, Term, [module(Module), syntax_errors(error)]), _, Term = '$skip'),
    (   Term == end_of_file
    ->  true
    ;   note_fluent_declaration(Term, Module),
        scan_included(Term, Path, Module, Seen),
        scan_terms(In, Path, Module, Seen)
    ).

%   Fluents declared in a file the domain includes count too.
scan_included(Term, Path, Module, Seen) :-
    (   Term = (:- include(Spec)),
        file_directory_name(Path, Dir),
        absolute_file_name(Spec, Included,
                           [relative_to(Dir), extensions(['', pl]), access(read), file_errors(fail)]),
        \+ memberchk(Included, Seen)
    ->  scan_file(Included, Module, [Included|Seen])
    ;   true
    ).

note_fluent_declaration(Term, Module) :-
    (   Term = fluent(Pattern), callable(Pattern)
    ->  functor(Pattern, Name, Arity0),
        Arity is Arity0 + 1,
        assertz(scanned_fluent(Module, Name, Arity))
    ;   true
    ).

:- multifile user:term_expansion/2.

%   The term being read belongs to the domain file that Module is loading
%   (not to a library it uses).  Defined before the hooks below, which
%   also run while this file loads.
loading_domain(Module) :-
    collecting(Module),
    prolog_load_context(module, Module).

%   Notes Message as a load error at the term being read (which is then
%   dropped).
refuse_term(Message) :-
    source_location(File, Line),
    assertz(collected(error, File, Line, Message)).

%   While a domain loads, each clause of a declared fluent is guarded
%   against sensed/2, and the first brings along the clause that answers
%   for native situations (golem_native) and the effect clauses of
%   sensed/2 for that fluent (golem_observation).
user:term_expansion((:- Directive), []) :-
    loading_domain(Module),
    \+ trusted(Module),
    \+ allowed_directive(Directive),
    format(string(Message), "the directive ~q is not allowed in a domain file (allowed: dynamic, discontiguous, multifile, include, ensure_loaded, use_module of a library, op, style_check, table)",
           [Directive]),
    refuse_term(Message).
user:term_expansion(Term, []) :-
    loading_domain(Module),
    \+ trusted(Module),
    \+ Term = (:- _),
    clause_problem(Term, Problem),
    !,
    refuse_term(Problem).
user:term_expansion(Term, Expanded) :-
    loading_domain(Module),
    \+ Term = (:- _),
    fluent_clause_head(Term, Head),
    functor(Head, Name, Arity),
    scanned_fluent(Module, Name, Arity),
    !,
    (   situation_clause_expansion(Term, true, Term1)
    ->  true
    ;   Term1 = Term
    ),
    fluent_clause_expansion(Term1, Arity, Guarded),
    (   sensing_added(Module, Name, Arity)
    ->  Expanded = Guarded
    ;   assertz(sensing_added(Module, Name, Arity)),
        native_clause(Name, Arity, Native),
        sensing_clauses(Name, Arity, Sensing),
        append([Native|Sensing], [Guarded], Expanded)
    ).
%   A clause of an undeclared predicate whose last argument is s0 or
%   do(A, S) is noted (and the next hook rewrites it): with both kinds it
%   is a fluent that lacks its declaration (undeclared_fluent_warning/2).
user:term_expansion(Term, _) :-
    loading_domain(Module),
    \+ Term = (:- _),
    note_situation_head(Module, Term),
    fail.
%   Every other clause that takes a situation apart reads native
%   situations too (golem_situation_patterns).
user:term_expansion(Term, Expanded) :-
    loading_domain(_),
    \+ Term = (:- _),
    situation_clause_expansion(Term, false, Expanded).

%!  clause_problem(+Clause, -Problem) is semidet.
%
%   Clauses a domain file may not have: clauses for another module (such
%   as user:message_hook/3) and hooks that would run code while files
%   load (term_expansion/2, goal_expansion/2).
clause_problem(Clause, Problem) :-
    (   Clause = (Head :- _) -> true ; Head = Clause ),
    (   Head = Module:Inner, nonvar(Module)
    ->  functor(Inner, Name, Arity),
        format(string(Problem), "a clause for ~w:~w/~d: a domain file may only define its own predicates",
               [Module, Name, Arity])
    ;   callable(Head),
        functor(Head, Name, Arity),
        memberchk(Name/Arity, [term_expansion/2, term_expansion/4, goal_expansion/2, goal_expansion/4])
    ->  format(string(Problem), "a clause for ~w/~d: a domain file may not hook into loading", [Name, Arity])
    ).

%!  allowed_directive(+Directive) is semidet.
%
%   Directives a domain file may use: declarations and loading its own
%   parts or libraries.  Anything else would run code when the domain
%   loads (domain files are data about the world, as far as golem knows).
allowed_directive(Directive) :-
    callable(Directive),
    functor(Directive, Name, Arity),
    allowed_directive(Name, Arity, Directive).

allowed_directive(dynamic, 1, _).
allowed_directive(discontiguous, 1, _).
allowed_directive(multifile, 1, _).
allowed_directive(include, 1, _).
allowed_directive(ensure_loaded, 1, _).
allowed_directive(op, 3, _).
allowed_directive(style_check, 1, _).
allowed_directive(table, 1, _).
allowed_directive(module, 2, _).
allowed_directive(use_module, 1, use_module(library(_))).
allowed_directive(use_module, 2, use_module(library(_), _)).

fluent_clause_head((Head :- _), Head) :- !, callable(Head).
fluent_clause_head(Head, Head) :- callable(Head).

readable_domain_file(File, Path) :-
    (   exists_directory(File)
    ->  load_error(File, 0, "is a directory, not a domain file")
    ;   absolute_file_name(File, Path0, [access(read), file_errors(fail)]),
        exists_file(Path0)
    ->  Path = Path0,
        size_file(Path, Size),
        max_domain_bytes(MaxBytes),
        (   Size > MaxBytes
        ->  Mi is MaxBytes // 1048576,
            format(string(Message), "the domain file is larger than ~d MiB", [Mi]),
            load_error(File, 0, Message)
        ;   true
        )
    ;   exists_file(File)
    ->  load_error(File, 0, "cannot read the domain file (permission denied)")
    ;   access_file(File, exist)
    ->  load_error(File, 0, "is not a regular file (a device, FIFO or socket); a domain file must be a regular file")
    ;   load_error(File, 0, "no such domain file")
    ).

load_error(File, Line, Message) :-
    throw(error(golem_error(load(File, Line), Message), _)).

record_exception(Path, E) :-
    message_text(E, Text),
    assertz(collected(error, Path, 0, Text)).

:- multifile user:message_hook/3.

%   While a domain loads, its errors and warnings are collected rather
%   than printed; while it is pre-scanned, they are dropped (the load
%   meets them again).  Location: the syntax error's own, or the clause being
%   loaded.
user:message_hook(_, Kind, _) :-
    memberchk(Kind, [error, warning]),
    scanning(_).                            % the load proper reports it
user:message_hook(Message, Kind, Lines) :-
    memberchk(Kind, [error, warning]),
    collecting(Module),
    message_location(Message, File, Line),
    located_message_text(Message, Lines, Text0),
    without_module_prefix(Text0, Module, Text),
    assertz(collected(Kind, File, Line, Text)).

%   Text without "Module:" before the domain's predicates: the module is
%   golem's name for the domain, not one its author wrote.
without_module_prefix(Text0, Module, Text) :-
    atom_concat(Module, ':', Prefix),
    atomic_list_concat(Parts, Prefix, Text0),
    atomic_list_concat(Parts, '', Atom),
    atom_string(Atom, Text).

%   The text of a message without the location it starts with (the
%   location is reported on its own).
located_message_text(error(syntax_error(What), file(_, _, LinePos, _)), _, Text) :-
    !,
    message_text(error(syntax_error(What), _), Detail),
    Column is LinePos + 1,
    format(string(Text), "~w (column ~d)", [Detail, Column]).
located_message_text(_, Lines, Text) :-
    lines_text(Lines, Text).

message_location(error(_, file(File, Line, _, _)), File, Line) :- !.
message_location(_, File, Line) :-
    source_location(File, Line),
    !.
message_location(_, File, 0) :-
    (   prolog_load_context(source, File)
    ->  true
    ;   File = unknown
    ).

lines_text(Lines, Text) :-
    with_output_to(string(Text0), print_message_lines(current_output, '', Lines)),
    split_string(Text0, "\n", " \t", Parts0),
    exclude(==(""), Parts0, Parts),
    atomic_list_concat(Parts, ' ', Atom),
    atom_string(Atom, Text).

message_text(E, Text) :-
    (   catch(phrase('$messages':translate_message(E), Lines), _, fail)
    ->  lines_text(Lines, Text)
    ;   format(string(Text), "~q", [E])
    ).

%!  prepare_domain(+Module) is det.
%
%   Declares the optional parts of a domain that Module leaves out
%   (exogenous actions, fluents, defined fluents, procedures, default
%   program) as empty, so that asking for them fails instead of raising.
prepare_domain(Module) :-
    forall(optional_declaration(Name, Arity),
           (   current_predicate(Module:Name/Arity)
           ->  true
           ;   dynamic(Module:Name/Arity)
           )).

%   The objects the domain's theory cannot tell apart (golem_symmetry)
%   depend on the domain alone: worked out once, here, for every recovery
%   search to read, with the static predicates whose extensions were not
%   looked at.
note_static_classes(Module) :-
    theory_classes(Module, Classes, Internal),
    assertz(Module:'$golem_symmetry'(Classes, Internal)).

%   Whether some clause takes situations apart (it was rewritten to call
%   golem_situation_patterns) depends on the domain alone: noted once, for
%   the searches that identify configurations by their world.  Noted
%   either way: asking an undefined predicate would consult the
%   autoloader's library index.
note_history_dependence(Module) :-
    (   domain_rule(Module, _, Body, _),
        sub_term(Sub, Body),
        nonvar(Sub),
        Sub = golem_situation_patterns:_
    ->  Dependent = true
    ;   Dependent = false
    ),
    assertz(Module:'$golem_history_dependent'(Dependent)).

optional_declaration(Name, Arity) :-
    declaration(Name/Arity, optional, _).

%!  check_domain(+File, +Module) is det.
check_domain(File, Module) :-
    (   current_predicate(Module:primitive_action/1),
        answers(File, Module, primitive_action(_))
    ->  true
    ;   load_error(File, 0, "the domain declares no primitive actions (primitive_action/1)")
    ),
    (   current_predicate(Module:poss/2)
    ->  true
    ;   load_error(File, 0, "the domain has no precondition axioms (poss/2)")
    ),
    (   ( answers(File, Module, primitive_action(sensed(_, _)))
        ; answers(File, Module, exogenous_action(sensed(_, _)))
        )
    ->  load_error(File, 0, "sensed/2 is golem's fictitious action for observed fluents (footnote 7); name the domain's action otherwise")
    ;   true
    ),
    forall(member(Kind, [fluent, defined_fluent]),
           check_declared_by_facts(Module, Kind)),
    forall(declared_fluent(Module, Kind, Pattern),
           check_fluent_defined(File, Module, Kind, Pattern)),
    forall(declared_fluent(Module, fluent, Pattern),
           check_fluent_scanned(File, Module, Pattern)),
    forall(domain_rule(Module, Head, Body, Ref),
           check_defined_calls(Module, Head, Body, Ref)),
    forall(clause(Module:proc(Head, Body), true, Ref),
           check_procedure(Module, Head, Body, Ref)),
    forall(clause(Module:default_program(Prog), true, Ref),
           check_default_program(Module, Prog, Ref)),
    forall(clause(Module:drawing(Drawing), Body, Ref),
           check_drawing(Module, Drawing, Body, Ref)).

%   Module:Goal has a solution, found within a budget: a declaration that
%   loops is a load error naming it, not a check that never ends.
answers(File, Module, Goal) :-
    check_inferences(Limit),
    catch(call_with_inference_limit(Module:Goal, Limit, Result), E, (Result = raised(E))),
    (   Result == inference_limit_exceeded
    ->  functor(Goal, Name, Arity),
        format(string(Message), "~w/~d did not answer within ~D inferences (does it loop?)", [Name, Arity, Limit]),
        load_error(File, 0, Message)
    ;   Result \= raised(_)
    ),
    !.

declared_fluent(Module, fluent, Pattern) :-
    clause(Module:fluent(Pattern), true).
declared_fluent(Module, defined_fluent, Pattern) :-
    clause(Module:defined_fluent(Pattern), true).

check_fluent_defined(File, Module, Kind, Pattern) :-
    (   callable(Pattern)
    ->  functor(Pattern, Name, Arity),
        Arity1 is Arity + 1,
        (   current_predicate(Module:Name/Arity1)
        ->  true
        ;   format(string(Msg), "~w ~w/~d is declared, but there are no clauses for ~w/~d (with the situation as last argument)",
                   [Kind, Name, Arity, Name, Arity1]),
            load_error(File, 0, Msg)
        )
    ;   format(string(Msg), "~w(~q): not a fluent name", [Kind, Pattern]),
        load_error(File, 0, Msg)
    ).

check_fluent_scanned(File, Module, Pattern) :-
    functor(Pattern, Name, Arity0),
    Arity is Arity0 + 1,
    (   scanned_fluent(Module, Name, Arity)
    ->  true
    ;   format(string(Msg), "fluent ~w/~d must be declared by a fluent/1 fact (in the domain file or a file it includes), not by a rule",
               [Name, Arity0]),
        load_error(File, 0, Msg)
    ).

%   The domain's own clauses with bodies (poss/2, axioms, helpers).
domain_rule(Module, Head, Body, Ref) :-
    current_predicate(Module:Name/Arity),
    functor(Head, Name, Arity),
    \+ predicate_property(Module:Head, imported_from(_)),
    clause(Module:Head, Body, Ref),
    Body \== true.

%   A fluent is declared by its pattern, as a fact: golem reads the
%   declarations without running them (a rule such as
%   fluent(level(N)) :- N > 0 cannot be asked which fluents it declares).
check_declared_by_facts(Module, Kind) :-
    Declaration =.. [Kind, _],
    (   clause(Module:Declaration, Condition, Ref),
        Condition \== true
    ->  clause_location(Ref, File, Line),
        format(string(Msg), "~w/1 declares a fluent by its pattern, as a fact (such as ~w(has(_))); this clause is a rule",
               [Kind, Kind]),
        load_error(File, Line, Msg)
    ;   true
    ).

%   Every goal a clause calls must exist: a predicate of the domain, a
%   built-in or a library predicate.  Otherwise the first run that reaches
%   it raises instead of the domain failing to load.
check_defined_calls(Module, Head, Body, Ref) :-
    (   called_goal(Body, Goal),
        \+ defined_goal(Module, Goal)
    ->  clause_location(Ref, File, Line),
        functor(Head, HName, HArity),
        functor(Goal, GName, GArity),
        format(string(Msg), "~w/~d calls ~w/~d, which is not defined", [HName, HArity, GName, GArity]),
        load_error(File, Line, Msg)
    ;   true
    ).


defined_goal(Module, Goal) :-
    (   predicate_property(Module:Goal, defined)
    ->  true
    ;   predicate_property(Module:Goal, autoload(_))
    ).

check_procedure(Module, Head, Body, Ref) :-
    catch(check_program(Body, Module, robot), error(golem_error(program, Why), _),
          (   clause_location(Ref, File, Line),
              functor(Head, Name, Arity),
              format(string(Msg), "procedure ~w/~d: ~w", [Name, Arity, Why]),
              load_error(File, Line, Msg)
          )).

check_default_program(Module, Prog, Ref) :-
    catch(check_program(Prog, Module, robot), error(golem_error(program, Why), _),
          (   clause_location(Ref, File, Line),
              format(string(Msg), "default_program: ~w", [Why]),
              load_error(File, Line, Msg)
          )).

%   A drawing names the domain's primitive fluents that the run report
%   draws as a picture (docs/design.md, "How a run is drawn").
check_drawing(Module, Drawing, Body, Ref) :-
    (   Body == true,
        drawing_fluents(Drawing, Needed),
        forall(member(Name/Arity, Needed),
               ( functor(Pattern, Name, Arity), declared_fluent(Module, fluent, Pattern) ))
    ->  true
    ;   clause_location(Ref, File, Line),
        (   Body \== true
        ->  Msg = "drawing/1 is declared by facts, not rules"
        ;   drawing_fluents(Drawing, Needed)
        ->  format(string(Msg), "drawing ~q: ~q must be declared primitive fluents (fluent/1)", [Drawing, Needed])
        ;   format(string(Msg), "~q is not a drawing: towers(On, Base) or places(At) (docs/design.md, \"How a run is drawn\")",
                   [Drawing])
        ),
        load_error(File, Line, Msg)
    ).

%   The fluents a drawing reads: towers(On, Base) stacks X on Y for each
%   On(X, Y) and stands X on the table for each Base(X); places(At) puts
%   each thing T in place P for each At(T, P), or the agent in P for each
%   At(P).
drawing_fluents(towers(On, Base), [On/2, Base/1]) :-
    atom(On), atom(Base).
drawing_fluents(places(At), [At/Arity]) :-
    atom(At),
    between(1, 2, Arity).

clause_location(Ref, File, Line) :-
    (   clause_property(Ref, file(File)),
        clause_property(Ref, line_count(Line))
    ->  true
    ;   File = unknown, Line = 0
    ).
