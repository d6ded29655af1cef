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
:- use_module('../../prolog/golem/ground_memo').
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

test(kept_classes_are_the_walks) :-
    % program_classes/3 keeps its answers for ground programs
    % (golem_ground_memo); asked twice, from an emptied table, they are
    % what the walk gives
    domain_text('things([a, b, c]). thing(X) :- things(L), member(X, L).', 'poss(pick(X), S) :- free(X, S).', Text),
    loaded(Text, M),
    M:'$golem_symmetry'(Static, Internal),
    forget_memo_answers,
    forall(member(Prog, [pick(a), pick(b) : pick(c), ?(things([a, b, c])) : pick(a), pi(x, ?(thing(x) & x @< b) : pick(x)),
                         pi(x, pick(x)), pick(_)]),
           ( golem_symmetry:classes_not_named(Static, Internal, Prog, Walk),
             program_classes(M, Prog, First),
             program_classes(M, Prog, Second),
             Walk-First == First-Second )).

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

%   Random facts over a few objects: pick(X) for some, rel(X, Y) for
%   some pairs; then each fact naming a again, with d (a's twin) in its
%   place, so that a and d can be swapped (and others may be too).
random_facts(Facts) :-
    Objects = [a, b, c, e],
    findall(pick(X), ( member(X, Objects), random(0, 3, R), R > 0 ), Picks),
    findall(rel(X, Y), ( member(X, Objects), member(Y, Objects), random(0, 4, R), R =:= 0 ), Rels),
    append(Picks, Rels, Facts0),
    findall(Twin, ( member(Fact, Facts0), sub_term(a, Fact), twin(Fact, Twin) ), Twins),
    append(Facts0, Twins, Facts).

twin(a, d) :- !.
twin(Term, Twin) :-
    compound(Term),
    !,
    Term =.. [Name|Arguments],
    maplist(twin, Arguments, Twins),
    Twin =.. [Name|Twins].
twin(Term, Term).

renamed(Name, Fact, Renamed) :-
    Fact =.. [_|Arguments],
    Renamed =.. [Name|Arguments].

:- begin_tests(repeated_extensions).

%   An extension with the arguments of an earlier one (as
%   exogenous_action(A) :- primitive_action(A) gives) is left out: the
%   classes are those of all the answers.
test(leaving_out_a_repeated_extension_keeps_the_classes, [forall(between(1, 300, Seed))]) :-
    set_random(seed(Seed)),
    random_facts(Facts),
    maplist(renamed(primitive_action), Facts, Primitive),
    maplist(renamed(exogenous_action), Facts, Exogenous),
    random_facts(Facts2),
    maplist(renamed(other), Facts2, Other0),
    include([F]>>( F = other(_) ), Other0, Other),  % other/1 only: its own arguments
    Extensions = [Other, Primitive, Exogenous],
    golem_symmetry:distinct_extensions(Extensions, [], Distinct),
    assertion(Distinct == [Other, Primitive]),
    append(Extensions, All),
    append(Distinct, Kept),
    golem_symmetry:answer_classes(All, [], FromAll),
    golem_symmetry:answer_classes(Kept, [], FromKept),
    assertion(FromKept == FromAll).
test(an_extension_with_other_arguments_is_kept) :-
    golem_symmetry:distinct_extensions([[p(a), p(b)], [q(a)], [r(b), r(a)]], [], Distinct),
    Distinct == [[p(a), p(b)], [q(a)]].

:- end_tests(repeated_extensions).
