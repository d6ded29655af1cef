/*  Unit tests of golem_constructs: the construct table and what follows
    from it (checking, printing, substitution), in plain swipl:

        swipl -g run_tests -t halt tests/prolog/test_constructs.pl
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/golem/constructs').
:- use_module('../../prolog/golem/programs').
:- use_module('../../prolog/golem/domain').
:- use_module('../../prolog/golem/syntax').
:- use_module('../../prolog/golem/ground_memo').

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

% program_instance/4 keeps what it answers for ground programs
% (golem_ground_memo).  Each random program is instantiated twice, the
% second time from what was kept, and both must be what the walk itself
% (instance_of_program/4) gives, with variables of their own.
:- begin_tests(kept_instances).

random_program(0, P) :- !,
    random_member(P, [nil, put(x), put(y), a, x, ?(has(x)), ?(some(x, has(x))), ?(has(y))]).
random_program(D, P) :-
    D1 is D - 1,
    random_between(1, 9, K),
    random_construct(K, D1, P).

random_construct(1, D, P1 : P2) :- random_program(D, P1), random_program(D, P2).
random_construct(2, D, (P1 | P2)) :- random_program(D, P1), random_program(D, P2).
random_construct(3, D, pi(V, P)) :- random_member(V, [x, y]), random_program(D, P).
random_construct(4, D, star(P)) :- random_program(D, P).
random_construct(5, D, if(has(x), P1, P2)) :- random_program(D, P1), random_program(D, P2).
random_construct(6, D, while(has(y), P)) :- random_program(D, P).
random_construct(7, D, conc(P1, P2)) :- random_program(D, P1), random_program(D, P2).
random_construct(8, D, twice(P)) :- random_program(D, P).
random_construct(9, D, prioritized_interrupts([interrupt(has(x), P), interrupt(z, has(z), put(z))])) :-
    random_program(D, P).

same_instance(Name, Prog) :-
    golem_constructs:instance_of_program(Name, V0, Prog, Expected),
    program_instance(Name, V1, Prog, P1),
    program_instance(Name, V2, Prog, P2),
    V0-Expected =@= V1-P1,
    V0-Expected =@= V2-P2,
    term_variables(V1-P1, Vars1),
    term_variables(V2-P2, Vars2),
    \+ ( member(A, Vars1), member(B, Vars2), A == B ).

test(kept_instances_are_the_walks, [true(Agree == 600)]) :-
    set_random(seed(13)),
    forget_memo_answers,
    findall(x, ( between(1, 300, _),
                 random_between(0, 5, D),
                 random_program(D, Prog),
                 member(Name, [x, y]),
                 same_instance(Name, Prog) ),
            Agreed),
    length(Agreed, Agree).
test(a_kept_instance_is_its_own_term) :-
    forget_memo_answers,
    Prog = (put(x) : pi(y, put(x) : put(y))),
    program_instance(x, V1, Prog, P1),
    V1 = b1,                              % binding one answer ...
    program_instance(x, V2, Prog, P2),    % ... leaves the kept one as it was
    var(V2),
    P1 == (put(b1) : pi(y, put(b1) : put(y))),
    P2 = (put(W) : pi(y, put(W2) : put(y))),
    W == V2, W2 == V2.
test(a_program_with_variables_is_walked_each_time) :-
    forget_memo_answers,
    program_instance(x, V, put(x) : put(Free), P),
    P = (put(V1) : put(Free1)),
    V1 == V, Free1 == Free.
test(new_rows_of_the_table_are_seen) :-
    % thrice/1 is an action until a module adds its row: what was kept
    % for it before must not answer after
    forget_memo_answers,
    program_instance(x, V1, thrice(x), P1),
    P1 = thrice(A1), A1 == V1,
    open_string(":- multifile golem_constructs:construct/2.
                 golem_constructs:construct(thrice(_), [program]).", Row),
    load_files(thrice_row, [stream(Row)]),
    close(Row),
    program_instance(x, V2, thrice(x), P2),
    P2 == thrice('$program_variable'(x, V2)).

test(what_is_kept_stays_bounded) :-
    % 3,000 programs of some 1,100 cells each: more than the table keeps
    forget_memo_answers,
    golem_ground_memo:max_kept_cells(Most),
    numlist(1, 100, Ns),
    forall(between(1, 3000, I),
           ( foldl([N, P0, (put(x, I, N) : P0)]>>true, Ns, nil, Prog),
             program_instance(x, _, Prog, _),
             kept_memo_cells(Cells),
             assertion(Cells =< Most) )),
    predicate_property(golem_ground_memo:kept_answer(_, _, _, _), number_of_clauses(Kept)),
    assertion(Kept < 3000),
    assertion(Kept > 0).

:- end_tests(kept_instances).
