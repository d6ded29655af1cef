/*  golem_symmetry: which objects a theory cannot tell apart, from what
    its static predicates answer rather than how they are spelled, and
    none where the theory reads names (a false symmetry would make the
    recovery search skip the world its plan goes through).

        swipl --on-error=status -g run_tests -t halt tests/prolog/test_symmetry.pl
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/golem/domain').
:- use_module('../../prolog/golem/symmetry').
:- use_module('../../prolog/golem/syntax').

%   A small domain: things that can be picked while free.  Objects is
%   the text that declares the things (thing/1), Extra more clauses.
domain_text(Objects, Extra, Text) :-
    atomic_list_concat(
        [ Objects, '\n',
          'primitive_action(pick(X)) :- thing(X).\n',
          'fluent(free(_)).\n',
          'free(X, s0) :- thing(X).\n',
          'free(X, do(A, S)) :- free(X, S), A \\= pick(X).\n',
          Extra, '\n' ], Text).

%   Classes of the domain with the default precondition, or with Poss.
classes(Objects, Extra, Classes) :-
    (   once(sub_atom(Extra, _, _, _, 'poss('))
    ->  Extra1 = Extra
    ;   atom_concat('poss(pick(X), S) :- free(X, S).\n', Extra, Extra1)
    ),
    domain_text(Objects, Extra1, Text),
    loaded(Text, Module),
    static_classes(Module, Classes).

loaded(Text, Module) :-
    flag(unit_symmetry_domain, N, N + 1),
    format(atom(Module), 'unit_symmetry_~d', [N]),
    tmp_file_stream(text, File, Out),
    write(Out, Text),
    close(Out),
    load_domain(File, Module, _),
    delete_file(File).

:- begin_tests(symmetry_from_extensions).

test(facts, [true(C == [[a, b, c]])]) :-
    classes('thing(a). thing(b). thing(c).', '', C).
test(objects_in_a_list, [true(C == [[a, b, c]])]) :-
    % things/1 serves thing/1 only: its list's order tells nothing
    classes('things([a, b, c]). thing(X) :- things(L), member(X, L).', '', C).
test(computed_predicate_tells_apart, [true(C == [[h1, h2]])]) :-
    % heavy/1 is computed from the names: h1 and h2 are heavy, l1 not
    classes('thing(h1). thing(h2). thing(l1).',
            'heavy(X) :- thing(X), sub_atom(X, 0, 1, _, h).\nposs(pick(X), S) :- free(X, S), heavy(X).', C).
test(computed_predicate_as_facts_agree, [true(C1 == C2)]) :-
    classes('thing(h1). thing(h2). thing(l1).',
            'heavy(X) :- thing(X), sub_atom(X, 0, 1, _, h).\nposs(pick(X), S) :- free(X, S), heavy(X).', C1),
    classes('thing(h1). thing(h2). thing(l1).',
            'heavy(h1). heavy(h2).\nposs(pick(X), S) :- free(X, S), heavy(X).', C2).
test(relation_between_objects, [true(C == [[a, b]])]) :-
    % next/2 links c to both a and b alike
    classes('thing(a). thing(b). thing(c).',
            'next(a, c). next(b, c).\nposs(pick(X), S) :- free(X, S), next(X, _).', C).
test(chain_breaks_symmetry, [true(C == [])]) :-
    classes('thing(a). thing(b). thing(c).',
            'next(a, b). next(b, c).\nposs(pick(X), S) :- free(X, S), next(X, _).', C).
test(actions_declared_as_facts, [true(C == [[a, b]])]) :-
    % only a and b can be picked
    domain_text('thing(a). thing(b). thing(c).', 'poss(pick(X), S) :- free(X, S).', Text0),
    atomic_list_concat(Parts, 'primitive_action(pick(X)) :- thing(X).', Text0),
    atomic_list_concat(Parts, 'primitive_action(pick(a)). primitive_action(pick(b)).', Text),
    loaded(Text, M),
    static_classes(M, C).

:- end_tests(symmetry_from_extensions).

:- begin_tests(symmetry_refused).

test(axiom_reads_a_name, [true(C == [])]) :-
    classes('thing(a). thing(bb). thing(cc).',
            'poss(pick(X), S) :- free(X, S), atom_length(X, 2).', C).
test(axiom_orders_names, [true(C == [])]) :-
    classes('thing(a). thing(b). thing(c).',
            'poss(pick(X), S) :- free(X, S), X @> a.', C).
test(axiom_names_an_object, [true(C == [[b, c]])]) :-
    classes('thing(a). thing(b). thing(c).',
            'poss(pick(X), S) :- free(X, S), X \\== a.', C).
test(predicate_not_a_relation_with_unbound_arguments, [true(C == [])]) :-
    % big(X) :- X @> m answers nothing when asked big(X), yet big(n) holds
    classes('thing(a). thing(n). thing(z).',
            'big(X) :- X @> m.\nposs(pick(X), S) :- free(X, S), big(X).', C).
test(equality_with_an_unbound_argument, [true(C == [])]) :-
    classes('thing(a). thing(b). thing(c).',
            'first(X) :- X == a.\nposs(pick(X), S) :- free(X, S), first(X).', C).
test(unbounded_extension, [true(C == [])]) :-
    classes('thing(a). thing(b).',
            'count(N) :- between(1, inf, N).\nposs(pick(X), S) :- free(X, S), count(1).', C).
test(program_orders_names, [true(C == [])]) :-
    domain_text('thing(a). thing(b). thing(c).', 'poss(pick(X), S) :- free(X, S).', Text),
    loaded(Text, M),
    program_classes(M, pi(x, ?(thing(x) & x @< b) : pick(x)), C).
test(program_names_an_object, [true(C == [[b, c]])]) :-
    domain_text('thing(a). thing(b). thing(c).', 'poss(pick(X), S) :- free(X, S).', Text),
    loaded(Text, M),
    program_classes(M, pick(a), C).
test(program_asks_an_internal_predicate, [true(C == [])]) :-
    domain_text('things([a, b, c]). thing(X) :- things(L), member(X, L).', 'poss(pick(X), S) :- free(X, S).', Text),
    loaded(Text, M),
    program_classes(M, (?(things([a, b, c])) : pick(a)), C).

:- end_tests(symmetry_refused).

:- begin_tests(symmetry_of_the_blocks_world).

%   The paper's blocks world and two spellings of it (its letters
%   computed from the names; its blocks in a list): the same classes.
%   Each file is loaded once, into a module of its own name.
blocks_classes(Relative, Classes) :-
    source_file(blocks_classes(_, _), Here),
    file_directory_name(Here, Dir),
    directory_file_path(Dir, Relative, File),
    file_base_name(File, Base),
    atom_concat(unit_symmetry_, Base, Module),
    (   current_module(Module) -> true ; load_domain(File, Module, _) ),
    static_classes(Module, Classes0),
    maplist(msort, Classes0, Classes1),
    msort(Classes1, Classes).

test(paper, [true(C == [[f, n], [i1, i2], [m1, m2], [o1, o2, o3], [r1, r2]])]) :-
    blocks_classes('../../domains/blocks/blocks.pl', C).
test(computed_letters, [true(C == Paper)]) :-
    blocks_classes('../../domains/blocks/blocks.pl', Paper),
    blocks_classes('../domains/spellings/computed_letters.pl', C).
test(listed_blocks, [true(C == Paper)]) :-
    blocks_classes('../../domains/blocks/blocks.pl', Paper),
    blocks_classes('../domains/spellings/listed_blocks.pl', C).

:- end_tests(symmetry_of_the_blocks_world).
