/*  Unit tests of golem_situation_patterns: clauses that take situations
    apart are rewritten to read either representation, and mean what
    they meant on do/s0 terms.

        swipl --on-error=status -g run_tests -t halt tests/prolog/test_situation_patterns.pl
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/golem/situation_patterns').
:- use_module('../../prolog/golem/domain').
:- use_module('../../prolog/golem/context').
:- use_module('../../prolog/golem/conditions').
:- use_module('../../prolog/golem/syntax').

:- prolog_load_context(directory, Dir),
   directory_file_path(Dir, '../domains/book/history.pl', Path),
   load_domain(Path, unit_history, _).

:- begin_tests(situation_patterns).

test(head_patterns_become_calls) :-
    situation_clause_expansion(bad(do(move(u, w), _)), false, (Head :- Body)),
    Head = bad(V),
    Body = golem_situation_patterns:situation_do(V1, move(u, w), _),
    V1 == V.
test(nested_and_initial_patterns) :-
    situation_clause_expansion(p(do(a, s0)), false, (p(V) :- G1, G2)),
    G1 = golem_situation_patterns:situation_do(V1, a, V0), V1 == V,
    G2 = golem_situation_patterns:situation_initial(V2), V2 == V0.
test(body_unification) :-
    situation_clause_expansion((q(S) :- S = do(A, _), r(A)), false, (q(S1) :- (U, _), r(_))),
    U = (S2 = _), S2 == S1.
test(a_primitive_fluent_keeps_its_head) :-
    situation_clause_expansion(on(x, do(a, s0)), true, _) -> fail ; true.
test(nothing_to_rewrite, [fail]) :-
    situation_clause_expansion(poss(a, S) :- clear(S), false, _).
test(situation_do_is_unification_on_do_terms) :-
    situation_do(do(a, s0), A, S0), A == a, S0 == s0,
    situation_do(X, b, s0), X == do(b, s0),
    \+ situation_do(s0, _, _).
test(situation_initial_is_unification_on_s0) :-
    situation_initial(s0), situation_initial(X), X == s0, \+ situation_initial(do(a, s0)).
test(rewritten_clauses_answer_as_written) :-
    golem_context([domain(unit_history)], C),
    holds(bad, do(move(u, w), s0), C),
    \+ holds(bad, do(move(w, u), s0), C),
    holds(toggled_twice, do(toggle, do(toggle, s0)), C),
    holds(fresh, s0, C), \+ holds(fresh, do(toggle, s0), C),
    holds(last_moved(u), do(move(u, w), s0), C).
test(the_domain_is_history_dependent) :-
    history_dependent(unit_history).
test(comparing_situations_is_a_problem, [nondet]) :-
    load_domain_text("primitive_action(a). poss(a, S) :- \\+ S == s0.\n", unit_compares),
    situation_pattern_problem(unit_compares, Problem),
    sub_string(Problem, _, _, _, "compares a situation term with ==").

:- end_tests(situation_patterns).

load_domain_text(Text, Module) :-
    tmp_file_stream(text, File, Out),
    write(Out, Text), close(Out),
    atom_concat(File, '.pl', Pl),
    rename_file(File, Pl),
    load_domain(Pl, Module, _),
    delete_file(Pl).
