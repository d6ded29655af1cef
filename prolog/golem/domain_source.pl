/*  golem_domain_source: a domain file read as data before it is loaded.

    Not in the paper, which trusts its axioms: golem may load a domain it
    is sent (docs/robustness.md, "Threat model").  Before SWI-Prolog loads
    a domain file, every term of it and of the files it includes is read
    here as a term, nothing executed, and refused when loading it could
    run code: a query (?- G), conditional compilation (:- if(G)), a
    module declaration, a directive the domain contract does not allow,
    a library not on the list below, a clause for another module or a
    hook into loading (DCG rules are translated first, so their heads
    count as written).  Operators the file declares are declared as it is
    read, so it reads as the load will read it.

    Then the clauses, DCG rules translated, go into a scratch module of
    their own, and each clause body is checked with SWI-Prolog's
    library(sandbox) (safe_goal/1, as SWISH and Pengines use it): it must
    call only the domain's own predicates and built-ins and library
    predicates the sandbox can prove safe.  A body it cannot prove safe
    is refused with its file and line and the goal at fault.  The domain
    as written is checked, not as golem's own expansions rewrite it.
*/
:- module(golem_domain_source,
          [ vet_domain_source/2,      % +Path, +Module
            max_domain_bytes/1        % -Bytes
          ]).

:- use_module(input_limits).
:- use_module(library(sandbox)).
:- use_module(library(lists)).
:- use_module(library(readutil), [read_file_to_string/3]).
:- use_module(library(occurs), [sub_term/2]).
:- use_module(library(apply)).

%!  vet_domain_source(+Path, +Module) is det.
%
%   Reads domain file Path (and what it includes) as Module will load it,
%   and throws error(golem_error(load(File, Line), Message), _) for the
%   first term or clause body that loading or running could not do
%   safely.  Syntax errors are left to the load, which reports them.
vet_domain_source(Path, Module) :-
    atom_concat(Module, '$vetting', Scratch),
    setup_call_cleanup(
        true,
        ( vet_file(Path, Module, Scratch, [Path], [], Clauses),
          check_bodies(Clauses, Scratch)
        ),
        wipe_module(Scratch)).

wipe_module(Scratch) :-
    forall(( current_predicate(Scratch:Name/Arity),
             functor(Head, Name, Arity),
             \+ predicate_property(Scratch:Head, imported_from(_))
           ),
           abolish(Scratch:Name/Arity)).

%   vet_file(+Path, +Module, +Scratch, +Including, +Clauses0, -Clauses):
%   Including is the chain of files that include Path (a cycle is an
%   error); Clauses are clause(Clause, File, Line), newest first.
vet_file(Path, Module, Scratch, Including, Clauses0, Clauses) :-
    read_file_to_string(Path, Text, []),
    (   text_nesting_line(Text, Line)
    ->  max_bracket_nesting(Limit),
        format(string(Message), "brackets nested deeper than ~d levels", [Limit]),
        load_error(Path, Line, Message)
    ;   true
    ),
    setup_call_cleanup(
        open_string(Text, In),
        vet_terms(In, Path, Module, Scratch, Including, Clauses0, Clauses),
        close(In)).

vet_terms(In, Path, Module, Scratch, Including, Clauses0, Clauses) :-
    catch(read_term(In, Term, [module(Module), syntax_errors(error), term_position(Position)]),
          error(syntax_error(_), _),
          Term = '$syntax_error'),
    (   Term == end_of_file
    ->  Clauses = Clauses0
    ;   Term == '$syntax_error'                % the load reports it, with its place
    ->  vet_terms(In, Path, Module, Scratch, Including, Clauses0, Clauses)
    ;   stream_position_data(line_count, Position, Line),
        vet_term(Term, Path, Line, Module, Scratch, Including, Clauses0, Clauses1),
        vet_terms(In, Path, Module, Scratch, Including, Clauses1, Clauses)
    ).

vet_term(Term, Path, Line, _, _, _, _, _) :-
    var(Term),
    !,
    load_error(Path, Line, "a variable is not a clause").
vet_term((?- _), Path, Line, _, _, _, _, _) :- !,
    load_error(Path, Line, "a query (?- ...) would run code when the domain loads").
vet_term((:- Directive), Path, Line, Module, Scratch, Including, Clauses0, Clauses) :- !,
    vet_directive(Directive, Path, Line, Module, Scratch, Including, Clauses0, Clauses).
vet_term((Head --> Body), Path, Line, Module, Scratch, _, Clauses0, Clauses) :- !,
    (   catch(dcg_translate_rule((Head --> Body), Clause), _, fail)
    ->  vet_clause(Clause, Path, Line, Module, Scratch, Clauses0, Clauses)
    ;   Clauses = Clauses0                     % the load reports it
    ).
vet_term(Clause, Path, Line, Module, Scratch, _, Clauses0, Clauses) :-
    vet_clause(Clause, Path, Line, Module, Scratch, Clauses0, Clauses).

vet_clause(Clause, Path, Line, _, Scratch, Clauses0, [clause(Clause, Path, Line)|Clauses0]) :-
    (   Clause = (Head :- _) -> true ; Head = Clause ),
    (   head_problem(Head, Problem)
    ->  load_error(Path, Line, Problem)
    ;   true
    ),
    catch(assertz(Scratch:Clause), _, true).   % a clause the load refuses: it says why

head_problem(Head, Problem) :-
    (   var(Head)
    ->  Problem = "a clause head is a variable"
    ;   Head = Qualifier:Inner
    ->  (   callable(Inner) -> functor(Inner, Name, Arity) ; Name = Inner, Arity = 0 ),
        format(string(Problem), "a clause for ~w:~w/~d: a domain file may only define its own predicates",
               [Qualifier, Name, Arity])
    ;   callable(Head),
        functor(Head, Name, Arity),
        loading_hook(Name, Arity)
    ->  format(string(Problem), "a clause for ~w/~d: a domain file may not hook into loading or messages",
               [Name, Arity])
    ).

%   Predicates SWI-Prolog calls on its own while it loads or prints.
loading_hook(term_expansion, 2).
loading_hook(term_expansion, 4).
loading_hook(goal_expansion, 2).
loading_hook(goal_expansion, 4).
loading_hook(message_hook, 3).
loading_hook(prolog_load_file, 2).
loading_hook(exception, 3).
loading_hook(portray, 1).

%   The directives of the domain contract (docs/design.md, "The domain
%   file"): declarations, operators, and loading its own parts or a
%   library of the list.
vet_directive(Directive, Path, Line, _, _, _, _, _) :-
    var(Directive),
    !,
    load_error(Path, Line, "a directive that is a variable would run code when the domain loads").
vet_directive(Declaration, Path, Line, _, Scratch, _, Clauses, Clauses) :-
    Declaration =.. [Kind, Indicators],
    memberchk(Kind, [dynamic, discontiguous, multifile, table]),
    !,
    (   qualified_indicator(Indicators, Qualified)
    ->  format(string(Message), "~w ~q: a domain file may only declare its own predicates", [Kind, Qualified]),
        load_error(Path, Line, Message)
    ;   Kind == (dynamic)
    ->  catch(dynamic(Scratch:Indicators), _, true)
    ;   true
    ).
vet_directive(op(Priority, Type, Names), Path, Line, Module, _, _, Clauses, Clauses) :- !,
    (   qualified_indicator(Names, Qualified)
    ->  format(string(Message), "op ~q: a domain file may only declare its own operators", [Qualified]),
        load_error(Path, Line, Message)
    ;   catch(op(Priority, Type, Module:Names), _, true)   % a bad one: the load reports it
    ).
vet_directive(style_check(_), _, _, _, _, _, Clauses, Clauses) :- !.
vet_directive(include(Spec), Path, Line, Module, Scratch, Including, Clauses0, Clauses) :- !,
    vet_part(include, Spec, Path, Line, Module, Scratch, Including, Clauses0, Clauses).
vet_directive(ensure_loaded(Spec), Path, Line, Module, Scratch, Including, Clauses0, Clauses) :- !,
    vet_part(ensure_loaded, Spec, Path, Line, Module, Scratch, Including, Clauses0, Clauses).
vet_directive(use_module(Spec), Path, Line, _, Scratch, _, Clauses, Clauses) :- !,
    vet_library(Spec, Path, Line, Scratch).
vet_directive(use_module(Spec, _), Path, Line, _, Scratch, _, Clauses, Clauses) :- !,
    vet_library(Spec, Path, Line, Scratch).
vet_directive(module(_, _), Path, Line, _, _, _, _, _) :- !,
    load_error(Path, Line, "a domain file is not a module: golem loads it into a module of its own (remove the module/2 declaration)").
vet_directive(Conditional, Path, Line, _, _, _, _, _) :-
    callable(Conditional),
    functor(Conditional, Name, _),
    memberchk(Name, [if, elif, else, endif]),
    !,
    load_error(Path, Line, "conditional compilation (:- if(...)) would run code when the domain loads").
vet_directive(Directive, Path, Line, _, _, _, _, _) :-
    allowed_libraries_text(Libraries),
    format(string(Message),
           "the directive ~q is not allowed in a domain file (allowed: dynamic, discontiguous, multifile, table, op, style_check, include and ensure_loaded of the domain's own files, use_module of ~w)",
           [Directive, Libraries]),
    load_error(Path, Line, Message).

qualified_indicator(Indicators, Qualified) :-
    sub_term(Qualified, Indicators),
    nonvar(Qualified),
    Qualified = _:_,
    !.

%   A file of the domain's own, read by the same rules; an include of a
%   file that includes it back is a cycle, which SWI-Prolog would follow
%   until its stacks run out.
vet_part(Kind, Spec, Path, Line, Module, Scratch, Including, Clauses0, Clauses) :-
    file_directory_name(Path, Dir),
    (   catch(absolute_file_name(Spec, Part, [relative_to(Dir), extensions(['', pl]), access(read),
                                             file_errors(fail)]), _, fail)
    ->  true
    ;   format(string(Message), "~w(~q): no such file", [Kind, Spec]),
        load_error(Path, Line, Message)
    ),
    (   exists_file(Part)
    ->  true
    ;   format(string(Message), "~w(~q): ~w is not a regular file", [Kind, Spec, Part]),
        load_error(Path, Line, Message)
    ),
    (   memberchk(Part, Including)
    ->  (   Kind == include
        ->  format(string(Message), "include(~q): ~w includes itself (a cycle)", [Spec, Part]),
            load_error(Path, Line, Message)
        ;   Clauses = Clauses0                 % loaded once: nothing more
        )
    ;   size_file(Part, Size),
        max_domain_bytes(MaxBytes),
        Size > MaxBytes
    ->  format(string(Message), "~w(~q): the file is larger than ~d MiB", [Kind, Spec, MaxBytes // 1048576]),
        load_error(Path, Line, Message)
    ;   vet_file(Part, Module, Scratch, [Part|Including], Clauses0, Clauses)
    ).

%   The libraries a domain may use: list processing and the like, whose
%   predicates the sandbox then checks call by call.
allowed_library(lists).
allowed_library(apply).
allowed_library(pairs).
allowed_library(ordsets).
allowed_library(assoc).
allowed_library(aggregate).
allowed_library(between).
allowed_library(yall).
allowed_library(apply_macros).
allowed_library(solution_sequences).

allowed_libraries_text(Text) :-
    findall(L, allowed_library(L), Ls),
    atomic_list_concat(Ls, ', ', Names),
    format(string(Text), "library(~w)", [Names]).

vet_library(library(Name), _, _, Scratch) :-
    atom(Name),
    allowed_library(Name),
    !,
    catch(use_module(Scratch:library(Name)), _, true).
vet_library(Spec, Path, Line, _) :-
    allowed_libraries_text(Libraries),
    format(string(Message), "use_module(~q): a domain file may use only ~w", [Spec, Libraries]),
    load_error(Path, Line, Message).

%!  max_domain_bytes(-Bytes) is det.
max_domain_bytes(67108864).

%   Every clause body must be one the sandbox proves safe.  The domain's
%   own predicates are looked into (they are in Scratch); when a body
%   fails through another clause's goal, the clause that calls the goal
%   itself is the one named.  All bodies are first proved at once, as
%   one conjunction (the clauses share no variables, so it is safe
%   exactly when each body is): the proof of a predicate many bodies
%   call is then made once.  Only when that fails is each body looked
%   into, to name the clause.
check_bodies(Clauses, Scratch) :-
    findall(Body, ( member(clause((_ :- Body), _, _), Clauses), Body \== true ), Bodies),
    conjunction(Bodies, All),
    \+ unsafe_body(Scratch:All, _),
    !.
check_bodies(Clauses, Scratch) :-
    reverse(Clauses, InOrder),
    findall(unsafe(Culprit, File, Line, Clause),
            ( member(clause(Clause, File, Line), InOrder),
              Clause = (_ :- Body),
              Body \== true,
              unsafe_body(Scratch:Body, Culprit)
            ),
            Unsafe),
    (   Unsafe == []
    ->  true
    ;   (   member(unsafe(Culprit, File, Line, Clause), Unsafe),
            calls_directly(Clause, Culprit)
        ->  true
        ;   Unsafe = [unsafe(Culprit, File, Line, Clause)|_]
        ),
        unsafe_message(Clause, Culprit, Message),
        load_error(File, Line, Message)
    ).

%!  conjunction(+Goals, -Conjunction) is det.
conjunction([], true).
conjunction([Goal], Goal) :- !.
conjunction([Goal|Goals], (Goal, Conjunction)) :-
    conjunction(Goals, Conjunction).

%   The sandbox stops at the first predicate that is not defined.  One of
%   the domain's own (defined by no clause here: declared multifile, or
%   really missing, which golem_domain's own check then names) is made an
%   empty one and the check goes on, so that nothing after it in the body
%   goes unchecked.  One of another module runs nothing: it cannot exist.
unsafe_body(Scratch:Goal, Culprit) :-
    sandbox_inferences(Limit),
    catch(( call_with_inference_limit(safe_goal(Scratch:Goal), Limit, Proof)
          ->  (   Proof == inference_limit_exceeded
              ->  Result = unsafe(proof_budget(Limit))
              ;   Result = safe
              )
          ;   Result = unsafe(unknown)
          ),
          E, Result = raised(E)),
    (   Result == safe
    ->  fail
    ;   Result = raised(error(existence_error(procedure, Scratch:Missing), _)),
        callable(Missing)
    ->  functor(Missing, Name, Arity),
        \+ current_predicate(Scratch:Name/Arity),
        dynamic(Scratch:Name/Arity),
        unsafe_body(Scratch:Goal, Culprit)
    ;   Result = raised(error(existence_error(_, _), _))
    ->  fail
    ;   Result = raised(E)
    ->  culprit(E, Culprit)
    ;   Result = unsafe(Culprit)
    ).

%   The sandbox's proof of a body walks the clauses it calls, and a
%   clause that calls itself with a larger argument (p(X) :- p(m:X))
%   makes it walk ever larger goals, each step costlier than the last (5 s
%   for 10^6 inferences here): the proof gets a budget.  The shipped and
%   test domains' proofs take at most 13,000 (all bodies at once).
sandbox_inferences(200000).

culprit(error(permission_error(_, _, Goal), _), Culprit) :- !,
    unqualified(Goal, Culprit).
culprit(error(instantiation_error, _), "a goal only known at run time (call/1 of a variable)") :- !.
culprit(E, E).

unqualified(Goal, Culprit) :-
    (   Goal = _:Inner -> Culprit = Inner ; Culprit = Goal ).

calls_directly((_ :- Body), Culprit) :-
    callable(Culprit),
    functor(Culprit, Name, Arity),
    sub_term(Goal, Body),
    callable(Goal),
    (   Goal = _:Inner -> true ; Inner = Goal ),
    callable(Inner),
    functor(Inner, Name, Arity),
    !.

unsafe_message((Head :- _), proof_budget(Limit), Message) :- !,
    functor(Head, Name, Arity),
    format(string(Message),
           "~w/~d could not be shown safe: library(sandbox)'s proof did not end within ~D inferences (does a clause call itself with ever larger arguments?); use --trusted-domain for a domain you trust",
           [Name, Arity, Limit]).
unsafe_message((Head :- _), Culprit, Message) :-
    functor(Head, Name, Arity),
    (   callable(Culprit)
    ->  functor(Culprit, CName, CArity),
        format(string(Message),
               "~w/~d calls ~w/~d, which a domain file may not run (it is not proven safe by library(sandbox); use --trusted-domain for a domain you trust)",
               [Name, Arity, CName, CArity])
    ;   format(string(Message),
               "~w/~d calls ~w, which a domain file may not run (use --trusted-domain for a domain you trust)",
               [Name, Arity, Culprit])
    ).

load_error(File, Line, Message) :-
    throw(error(golem_error(load(File, Line), Message), _)).
