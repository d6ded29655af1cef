/*  Unit tests of golem_constructs: the construct table and what follows
    from it (checking, printing, substitution), in plain swipl:

        swipl -g run_tests -t halt tests/prolog/test_constructs.pl
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/golem/constructs').
:- use_module('../../prolog/golem/programs').
:- use_module('../../prolog/golem/domain').
:- use_module('../../prolog/golem/syntax').

% The toy domain of the C++ tests, loaded once into a module of its own.
:- prolog_load_context(directory, Dir),
   directory_file_path(Dir, '../domains/toy.pl', Toy),
   load_domain(Toy, toy_constructs, _).

:- begin_tests(construct_table).

test(constructs_are_constructs) :-
    forall(member(P, [nil, ?(true), a : b, (a | b), pi(x, a), star(a), if(true, a, b), while(true, a)]),
           program_construct(P)).
test(actions_and_calls_are_not, [fail]) :-
    ( program_construct(move(a, b)) ; program_construct(tower) ; program_construct(_) ).
test(substitute_shadows_inner_binders) :-
    substitute(x, v, put(x) : pi(x, put(x)) : ?(some(x, has(x))) : ?(has(x)), T),
    T == (put(v) : pi(x, put(x)) : ?(some(x, has(x))) : ?(has(v))).
test(pi_variable_as_a_program) :-
    program_instance(a, V, ?(primitive_action(a)) : a, P),
    P = (?(primitive_action(V1)) : '$program_variable'(a, V2)),
    V1 == V, V2 == V.
test(straight_line) :-
    straight_line(a : (b : nil) : c, [a, b, c]),
    \+ straight_line(a : ?(true), _),
    \+ straight_line((a | b), _).

:- end_tests(construct_table).

% A construct added through the table alone: twice(P) (a program), and
% each(V, P) (a binder), as a module of constructs would add them.
% Checking, printing and substitution handle them with no other change.
:- multifile golem_constructs:construct/2.
golem_constructs:construct(twice(_), [program]).
golem_constructs:construct(each(_, _), [binder, program]).

:- begin_tests(added_construct).

test(checked_as_a_program) :-
    check_program(twice(put(x1) : a), toy_constructs, robot),
    check_program(each(x, put(x)), toy_constructs, robot).
test(its_program_argument_is_checked, [throws(error(golem_error(program, _), _))]) :-
    check_program(twice(fly), toy_constructs, robot).
test(its_binder_must_be_a_name, [throws(error(golem_error(program, _), _))]) :-
    check_program(each(f(x), put(x)), toy_constructs, robot).
test(printed_with_its_program_in_the_paper_layout) :-
    program_text(twice(put(x1) : a), Text),
    Text == "twice(put(x1) : a)".
test(substituted_inside) :-
    program_instance(x, v, twice(put(x) : x), P),
    P == twice(put(v) : '$program_variable'(x, v)).
test(its_binder_shadows) :-
    substitute(x, v, each(x, put(x)) : put(x), T),
    T == (each(x, put(x)) : put(v)).

:- end_tests(added_construct).
