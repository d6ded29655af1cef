/*  Unit tests of the semantics modules in plain swipl (regression
    evaluator, no native store): Trans and Final, holds/3, Do, the
    lookahead and its witnesses, the monitor and Recover.

        swipl --on-error=status -g run_tests -t halt tests/prolog/test_semantics.pl
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/golem/domain').
:- use_module('../../prolog/golem/context').
:- use_module('../../prolog/golem/transitions').
:- use_module('../../prolog/golem/conditions').
:- use_module('../../prolog/golem/interpreters').
:- use_module('../../prolog/golem/lookahead').
:- use_module('../../prolog/golem/monitor').
:- use_module('../../prolog/golem/recovery').
:- use_module('../../prolog/golem/syntax').

:- prolog_load_context(directory, Dir),
   forall(member(Name-File, [toy-'../domains/toy.pl', lamps-'../domains/book/lamps.pl']),
          ( directory_file_path(Dir, File, Path),
            atom_concat(unit_, Name, Module),
            load_domain(Path, Module, _) )).

ctx(Domain, Ctx) :- ctx(Domain, [], Ctx).
ctx(Domain, Options, Ctx) :-
    atom_concat(unit_, Domain, Module),
    golem_context([domain(Module)|Options], Ctx).

:- begin_tests(trans_and_final).

test(an_action_steps_when_possible) :-
    ctx(toy, C),
    findall(P-S, trans(put(x1), s0, P, S, C), [nil-do(put(x1), s0)]),
    \+ trans(b, s0, _, _, C).
test(sequence_steps_its_second_part_when_the_first_is_final) :-
    ctx(toy, C),
    findall(S, trans(nil : a, s0, _, S, C), [do(a, s0)]).
test(a_pi_is_final_when_an_instance_of_its_body_is) :-
    ctx(toy, C),
    final(pi(x, nil), s0, C),
    \+ final(pi(x, ?(true) : nil), s0, C),              % opens with a test: never final
    \+ final(pi(x, (?(true) : nil) : nil), s0, C),
    final(pi(x, (?(true) : nil) | nil), s0, C),          % a choice: its second branch is
    final(pi(x, star(?(true))), s0, C).
test(choice_in_order) :-
    ctx(toy, C),
    findall(S, trans((a | put(x1)), s0, _, S, C), [do(a, s0), do(put(x1), s0)]).
test(star_and_nil_are_final, [nondet]) :-
    ctx(toy, C),
    final(star(a), s0, C), final(nil, s0, C), \+ final(a, s0, C), \+ final(?(true), s0, C).
test(if_under_pi_binds_its_test) :-
    ctx(lamps, C),
    findall(S, trans(pi(n, if(on(n), mark(n), nil)), s0, _, S, C), [do(mark(1), s0), do(mark(2), s0)]).
test(while_under_pi_keeps_its_binding) :-
    ctx(lamps, C),
    once(trans(pi(n, while(on(n), down(n))), s0, P, _, C)),
    P == (nil : while(on(1), down(1))).

:- end_tests(trans_and_final).

:- begin_tests(holds).

test(connectives, [nondet]) :-
    ctx(toy, C),
    holds(neg(has(x1)) & (count(0) v has(x2)), s0, C),
    holds(all(x, item(x) => neg(has(x))), s0, C),
    \+ holds(some(x, has(x)), s0, C).
test(floundering_is_an_error, [throws(error(golem_error(floundering, _), _))]) :-
    ctx(toy, C),
    holds(neg(has(_)), s0, C).

:- end_tests(holds).

:- begin_tests(lookahead).

test(do_in_depth_first_order) :-
    ctx(toy, C),
    findall(S, offline((a | put(x1)) : ?(true), s0, S, C), [do(a, s0), do(put(x1), s0)]).
test(terminates_leaves_a_witness) :-
    ctx(toy, C),
    terminates(put(x1) : put(x2), s0, W, C),
    W = witness(_, s0, [], [step(_, do(put(x1), s0), _), step(_, do(put(x2), do(put(x1), s0)), _)]).
test(cautious_step_follows_its_witness) :-
    ctx(toy, C),
    cautious_step(put(x1) : put(x2), s0, none, P1, S1, W, C),
    cautious_step(P1, S1, W, _, S2, _, C),
    S2 == do(put(x2), do(put(x1), s0)).
test(the_reference_lookahead_keeps_no_witness) :-
    ctx(toy, [lookahead(reference)], C),
    cautious_step(put(x1) : put(x2), s0, none, _, _, W, C),
    W == none.
% Without the native store (plain swipl) the complete lookahead has no
% breadth-first search to run beside the listing's: past its budget of
% inferences it is the listing's search, and gives the listing's step.
test(complete_is_the_listing_past_its_budget_in_plain_swipl) :-
    ctx(toy, [lookahead_inferences(50)], C),
    cautious_step((a | put(x1)) : put(x2) : ?(has(x1)), s0, none, _, S1, _, C),
    S1 == do(put(x1), s0).

:- end_tests(lookahead).

:- begin_tests(monitor).

test(a_harmless_disturbance_is_irrelevant) :-
    ctx(toy, C),
    monitor_exogenous(a, put(x1), s0, irrelevant(do(a, s0)), C).
test(a_relevant_disturbance_is_recovered_by_the_shortest_plan, [nondet]) :-
    ctx(toy, C),
    monitor_exogenous(drop(x1), ?(has(x1)), do(put(x1), s0), Outcome, C),
    Outcome = recovered(_, [put(x1)], put(x1) : ?(has(x1)), true).
test(an_impossible_disturbance_is_refused) :-
    ctx(toy, C),
    monitor_exogenous(drop(x1), nil, s0, impossible(Why), C),
    sub_string(Why, _, _, _, "has(x1) does not hold").
test(recover_the_paper_s_way, [nondet]) :-
    ctx(toy, [recovery(reference)], C),
    recover(?(has(x1) & has(x2)), s0, s0, recovered(Plan, _, true), C),
    Plan == [put(x1), put(x2)].

:- end_tests(monitor).
