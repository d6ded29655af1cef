/*  golem_constructs: the table of program constructs (Section 2.1).

    One row per construct: its form and what each argument is, a program,
    a condition, or the name a binder introduces.  A term that is none of
    these is a procedure call or an action.  The rest of golem reads the
    table rather than listing constructs again: program_construct/1,
    checking and printing (golem_programs), substitute/4 and
    program_instance/4 (the paper's delta^v_x, footnote 3, for pi and the
    quantifiers), the straight-line test, and the C++ builder's generic
    construct (golem/build.hpp).  Adding a construct means its Trans and
    Final clauses, a row here, and a printing rule only if it prints
    specially (as : and | do).

    '$program_variable'(Name, X) is not written by users: it is what a pi
    variable used as a program (Reiter's pi(a, ?(primitive_action(a)) :
    a)) becomes when the pi is entered, so that its value, bound later by
    a test, is executed only if it is an action of the domain.
*/
:- module(golem_constructs,
          [ construct/2,              % ?Construct, ?ArgumentKinds
            program_construct/1,      % ?Prog
            internal_construct/1,     % ?Prog
            program_instance/4,       % +Name, +Value, +Prog, -Prog1
            substitute/4,             % +Name, +Value, +Term, -Term1
            binds/2,                  % +Term, -Name
            straight_line/2,          % +Prog, -Actions
            table_generation/1        % -Generation
          ]).

:- use_module(library(lists)).
:- use_module(ground_memo).

% Rows may come from other modules (a construct family of its own), as
% multifile clauses.
:- multifile construct/2.

%!  construct(?Construct, ?ArgumentKinds) is nondet.
%
%   Construct (each row's arguments are unbound, so a program unifies
%   with its row and binds nothing of its own) is a program construct whose arguments
%   are, in order, of ArgumentKinds: program, programs (a list of
%   programs), condition, binder (the name it binds in the arguments
%   after it), name (a pi variable's name, kept as it is) or value.
construct(nil, []).
construct(?(_), [condition]).
construct(_ : _, [program, program]).
construct(_ | _, [program, program]).
construct(pi(_, _), [binder, program]).
construct(star(_), [program]).
construct(if(_, _, _), [condition, program, program]).
construct(while(_, _), [condition, program]).
% ConGolog (De Giacomo, Lesperance & Levesque, AIJ 2000), its interrupts
% as IndiGolog writes them, and IndiGolog's search block.
construct(conc(_, _), [program, program]).
construct(pconc(_, _), [program, program]).
construct(iconc(_), [program]).
construct(interrupt(_, _), [condition, program]).
construct(interrupt(_, _, _), [binder, condition, program]).
construct(prioritized_interrupts(_), [programs]).
construct(search(_), [program]).
construct('$program_variable'(_, _), [name, value]).

%!  table_generation(-Generation) is det.
%
%   The generation at which the table last changed (rows come from other
%   modules too): what is kept of a walk that reads the table
%   (golem_ground_memo) is kept under it.  It is asked at every kept
%   walk, and predicate_property/2 took 3% of the 5.2 trace's
%   instructions to answer it; where SWI-Prolog has it, the attribute is
%   read as predicate_property/2 reads it, without the property lookup.
:- if(current_predicate(system:'$get_predicate_attribute'/3)).
table_generation(Generation) :-
    '$get_predicate_attribute'(golem_constructs:construct(_, _), last_modified_generation, Generation).
:- else.
table_generation(Generation) :-
    predicate_property(construct(_, _), last_modified_generation(Generation)).
:- endif.

%!  internal_construct(?Prog) is semidet.
%
%   Prog is a construct golem makes while running, never written in a
%   program.
internal_construct('$program_variable'(_, _)).

%!  program_construct(?Prog) is semidet.
%
%   Prog is built by a program construct (not a call or an action).
program_construct(Prog) :-
    nonvar(Prog),
    construct(Prog, _).           % indexed on Prog; binds only the row's own variables

%!  program_instance(+Name, +Value, +Prog, -Prog1) is det.
%
%   Prog1 is Prog with the pi variable Name replaced by Value: in
%   conditions and the arguments of actions and calls as the paper's
%   substitution does, and where Name stands as a program by
%   '$program_variable'(Name, Value).  An inner binder of the same Name
%   shadows it.
program_instance(Name, Value, Prog, Prog1) :-
    (   var(Value),                       % Trans and Final of pi: a fresh variable
        atom(Name)
    ->  table_generation(Rows),
        memo_answer(program_instance, instance(Rows, Name, Prog), X-Instance,
                    instance_of_program(Name, X, Prog, Instance)),
        Value = X,
        Prog1 = Instance
    ;   instance_of_program(Name, Value, Prog, Prog1)
    ).

%   program_instance/4 worked out, over the whole of Prog: the search's
%   Trans and Final of one pi meet it again and again, so
%   program_instance/4 keeps what it answers for a ground Prog
%   (golem_ground_memo), with the construct table's generation in the key.
instance_of_program(Name, Value, Prog, Prog1) :-
    (   Prog == Name
    ->  Prog1 = '$program_variable'(Name, Value)
    ;   var(Prog)
    ->  Prog1 = Prog
    ;   program_construct(Prog)
    ->  (   Prog = pi(Inner, _), Inner == Name
        ->  Prog1 = Prog
        ;   compound(Prog)
        ->  construct(Prog, Kinds),
            compound_name_arguments(Prog, F, Args),
            arguments_instance(Kinds, Args, Name, Value, Args1),   % on every pi step: no maplist closure
            compound_name_arguments(Prog1, F, Args1)
        ;   Prog1 = Prog
        )
    ;   substitute(Name, Value, Prog, Prog1)
    ).

arguments_instance([], [], _, _, []).
arguments_instance([Kind|Kinds], [Arg|Args], Name, Value, [Arg1|Args1]) :-
    argument_instance(Name, Value, Kind, Arg, Arg1),
    arguments_instance(Kinds, Args, Name, Value, Args1).

argument_instance(Name, Value, program, Arg, Arg1) :- !,
    instance_of_program(Name, Value, Arg, Arg1).
argument_instance(Name, Value, programs, Args, Args1) :-
    is_list(Args),
    !,
    programs_instance(Args, Name, Value, Args1).
argument_instance(_, _, binder, Arg, Arg) :- !.
argument_instance(_, _, name, Arg, Arg) :- !.
argument_instance(Name, Value, _, Arg, Arg1) :-
    substitute(Name, Value, Arg, Arg1).

programs_instance([], _, _, []).
programs_instance([P|Ps], Name, Value, [P1|Ps1]) :-
    instance_of_program(Name, Value, P, P1),
    programs_instance(Ps, Name, Value, Ps1).

%!  substitute(+Name, +Value, +Term, -Term1) is det.
%
%   Term1 is Term with every occurrence of Name replaced by Value: the
%   paper's delta^v_x (footnote 3), used by pi, some and all.  Name is
%   an atom (pi(b1, ...)) or a Prolog variable; an inner pi, some or all
%   that binds the same Name shadows it.
substitute(Name, Value, Term, Term1) :-
    (   Term == Name
    ->  Term1 = Value
    ;   \+ compound(Term)
    ->  Term1 = Term
    ;   binds(Term, Inner), Inner == Name
    ->  Term1 = Term
    ;   compound_name_arguments(Term, F, Args),
        substitute_list(Args, Name, Value, Args1),      % on every pi step: no maplist closure
        compound_name_arguments(Term1, F, Args1)
    ).

substitute_list([], _, _, []).
substitute_list([A|As], Name, Value, [A1|As1]) :-
    substitute(Name, Value, A, A1),
    substitute_list(As, Name, Value, As1).

%!  binds(+Term, -Name) is semidet.
%
%   Term introduces a variable named Name for what follows it: a program
%   construct with a binder argument (pi), or a quantifier of conditions
%   (some, all).
binds(some(Name, _), Name) :- !.
binds(all(Name, _), Name) :- !.
binds(Term, Name) :-
    construct(Term, Kinds),
    nth1(I, Kinds, binder),
    !,
    arg(I, Term, Name).

%!  straight_line(+Prog, -Actions) is semidet.
%
%   Prog is a sequence of actions (nil for none), the form of Recover's
%   plans and of most exogenous programs.
straight_line(Prog, Actions) :-
    callable(Prog),
    (   Prog = (A : B)
    ->  straight_line(A, As),
        straight_line(B, Bs),
        append(As, Bs, Actions)
    ;   Prog == nil
    ->  Actions = []
    ;   \+ program_construct(Prog),
        Actions = [Prog]
    ).
