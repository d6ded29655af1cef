/*  golem_frame_axioms: which successor-state axioms end in a frame the
    native store carries over in C++, with which guards and effects.
    (That the store's lists are the axioms' is the differential test in
    tests/test_native_evaluator.cpp, on the same domain.)

        swipl --on-error=status -g run_tests -t halt tests/prolog/test_frame_axioms.pl
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/golem/domain').
:- use_module('../../prolog/golem/frame_axioms').

:- prolog_load_context(directory, Dir),
   directory_file_path(Dir, '../domains/frames/frames.pl', Frames),
   load_domain(Frames, frame_axioms_test, _),
   directory_file_path(Dir, '../../domains/blocks/blocks.pl', Blocks),
   load_domain(Blocks, frame_axioms_blocks, _).

frame(Fluent, Frame) :-
    frame_axiom(frame_axioms_test, Fluent, Frame).

%   The solutions Template of the effects predicate of Fluent, called
%   with Args.
effects(Fluent, Args, Template, Solutions) :-
    frame(Fluent, frame(Effects, _, _)),
    Goal =.. [Effects|Args],
    findall(Template, frame_axioms_test:Goal, Solutions).

:- begin_tests(frame_axioms).

test(the_blocks_world_axioms_all_end_in_frames) :-
    frame_axiom(frame_axioms_blocks, on/2, On),
    On == frame('$golem_effects_on_3', [guard(moveToTable, [head(1)]), guard(move, [head(1), fresh(1)])],
                [move/2]),
    frame_axiom(frame_axioms_blocks, clear/1, Clear),
    Clear == frame('$golem_effects_clear_2', [guard(move, [fresh(1), head(1)])], [move/2, moveToTable/1]).
test(guards_by_constants_repeated_variables_negation_and_not) :-
    frame(painted/2, Frame),
    Frame == frame('$golem_effects_painted_3',
                   [ guard(paint, [head(1), fresh(1)]),
                     guard(swap, [fresh(1), fresh(1)]),
                     guard(touch, [value(c)]) ],
                   [paint/2]).
test(no_guards_and_no_arguments) :-
    frame(touched/1, Touched),
    Touched == frame('$golem_effects_touched_2', [], [touch/1]),
    frame(light/0, Light),
    Light == frame('$golem_effects_light_1', [guard(toggle, [])], [toggle/0]).
test(the_effects_are_the_other_clauses_and_the_first_disjunct_in_order) :-
    effects(lifted/1, [N, do(A, s0)], N-A, Lifted),
    Lifted = [N0-A0],
    A0 == lift(N0),
    effects(painted/2, [X, C, do(paint(b, blue), s0)], X-C, Painted),
    Painted == [b-blue],
    effects(light/0, [do(toggle, s0)], toggled, Light),
    Light == [].                                     % the light is on in s0
test(the_actions_the_effects_can_have_solutions_for) :-
    frame(lifted/1, frame(_, _, Lifted)),            % the action in a clause's head
    Lifted == [lift/1],
    frame(seen/1, frame(_, _, Seen)),                % a disjunction, A = P and P = A, then a fluent
    Seen == [swap/2, touch/1],
    frame(counted/1, frame(_, _, Counted)),          % something read before the action
    Counted == any.
test(the_effects_are_asserted_once) :-
    frame(touched/1, frame(Touched, _, _)),
    frame(touched/1, _),
    functor(Head, Touched, 2),
    aggregate_all(count, clause(frame_axioms_test:Head, _), Clauses),
    Clauses == 1.
test(no_frame_when_a_clause_for_do_follows_it_or_a_test_is_not_of_the_action) :-
    frame(paired/1, Paired),
    Paired == none,
    frame(last_swap/2, LastSwap),
    LastSwap == none.

% The rules, worked out from the clauses by hand: variables are numbered
% as first met in the action's pattern, then in the literals.
test(the_blocks_world_effects_are_rules) :-
    effect_rules(frame_axioms_blocks, on/2, On),
    On == rules([rule(action(move, [var(1), var(2)]), [], [var(1), var(2)])]),
    effect_rules(frame_axioms_blocks, ontable/1, OnTable),
    OnTable == rules([rule(action(moveToTable, [var(1)]), [], [var(1)])]),
    effect_rules(frame_axioms_blocks, clear/1, Clear),       % (A = move(Y, _) ; A = moveToTable(Y)), on(Y, X, S)
    Clear == rules([ rule(action(move, [var(1), var(2)]), [fluent(on, [var(1), var(3)])], [var(3)]),
                     rule(action(moveToTable, [var(1)]), [fluent(on, [var(1), var(2)])], [var(2)]) ]).
test(rules_in_clause_then_disjunct_then_alternative_order) :-
    effect_rules(frame_axioms_test, lifted/1, Lifted),     % the action in the head
    Lifted == rules([rule(action(lift, [var(1)]), [], [var(1)])]),
    effect_rules(frame_axioms_test, seen/1, Seen),         % A = P, then P = A
    Seen == rules([ rule(action(touch, [var(1)]), [fluent(painted, [var(1), var(2)])], [var(2)]),
                    rule(action(swap, [var(1), var(2)]), [fluent(painted, [var(1), var(3)])], [var(3)]) ]).
test(rules_with_no_arguments_joins_and_a_variable_twice) :-
    effect_rules(frame_axioms_test, lit/1, Lit),
    Lit == rules([rule(action(touch, [var(1)]), [fluent(light, [])], [var(1)])]),
    effect_rules(frame_axioms_test, twin/1, Twin),
    Twin == rules([rule(action(swap, [var(1), var(2)]),
                        [fluent(painted, [var(2), var(3)]), fluent(painted, [var(1), var(3)])],
                        [var(1)])]),
    effect_rules(frame_axioms_test, same/1, Same),
    Same == rules([rule(action(touch, [var(1)]), [fluent(last_swap, [var(2), var(2)])], [var(1)])]).
test(effects_that_ask_anything_else_are_left_to_prolog) :-
    effect_rules(frame_axioms_test, light/0, Light),       % \+ light(S)
    Light == none,
    effect_rules(frame_axioms_test, counted/1, Counted),   % thing(X) before the action
    Counted == none,
    effect_rules(frame_axioms_test, marked/1, Marked),     % a defined fluent
    Marked == none,
    effect_rules(frame_axioms_test, paired/1, Paired),     % no frame
    Paired == none,
    effect_rules(frame_axioms_test, tagged/2, Tagged),     % rules; compound actions go to Prolog (store.cpp)
    Tagged == rules([rule(action(tag, [var(1), var(2)]), [], [var(1), var(2)])]).

:- end_tests(frame_axioms).
