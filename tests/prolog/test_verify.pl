/*  golem_verify's pieces that need no native store, in plain swipl: the
    default postcondition (the test a program ends in) and Section 6's
    properties at one monitor call, with the paper's regression evaluator.
    The search itself needs the native store (tests/test_verify.cpp).

        swipl --on-error=status -g run_tests -t halt tests/prolog/test_verify.pl
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/golem/domain').
:- use_module('../../prolog/golem/context').
:- use_module('../../prolog/golem/evaluator').
:- use_module('../../prolog/golem/verify').
:- use_module('../../prolog/golem/syntax').

:- prolog_load_context(directory, Dir),
   directory_file_path(Dir, '../domains/verify/fragile.pl', Fragile),
   load_domain(Fragile, unit_verify_fragile, _),
   directory_file_path(Dir, '../domains/verify/three_blocks.pl', Blocks),
   load_domain(Blocks, unit_verify_blocks, _).

ctx(Ctx) :- golem_context([domain(unit_verify_fragile)], Ctx).

%   The situation after Actions from S0.
after(Actions, S, Ctx) :-
    initial_situation(S0, Ctx),
    foldl([A, S1, S2]>>successor(A, S1, S2, Ctx), Actions, S0, S).

:- begin_tests(final_test).

test(sequence) :-
    final_test((pickup : go(r2) : putdown : ?(delivered)), unit_verify_fragile, C),
    C == delivered.
test(procedure_body, [true(C == ontable(a))]) :-
    % unstack is a procedure; the program's own last test comes after it
    final_test((unstack : ?(ontable(a))), unit_verify_blocks, C).
test(ends_in_an_action, [fail]) :-
    final_test((?(delivered) : putdown), unit_verify_fragile, _).
test(ends_in_a_choice, [fail]) :-
    % either branch may end the program: there is no one final test
    final_test((?(delivered) | ?(holding)), unit_verify_fragile, _).
test(procedure_without_final_test, [fail]) :-
    final_test(unstack, unit_verify_blocks, _).

:- end_tests(final_test).

:- begin_tests(one_monitor_call).

% After pickup and a drop the vase is broken for good: no plan repairs it.
test(unrecoverable_passes_weak) :-
    ctx(Ctx), after([pickup, drop], S1, Ctx), after([pickup], S, Ctx),
    check_at_monitor_call(weak, delivered, true, (go(r2) : putdown : ?(delivered)), S,
                          unrecoverable(S1, bound(3)), none, V, 0, Ctx),
    V == holds.
test(unrecoverable_fails_strong) :-
    ctx(Ctx), after([pickup, drop], S1, Ctx), after([pickup], S, Ctx),
    check_at_monitor_call(strong, delivered, true, (go(r2) : putdown : ?(delivered)), S,
                          unrecoverable(S1, bound(3)), none, V, 0, Ctx),
    V == fails(no_program(bound(3))).
test(q_false_is_not_checked) :-
    ctx(Ctx), after([pickup, drop], S1, Ctx), after([pickup], S, Ctx),
    check_at_monitor_call(strong, delivered, neg(holding), (go(r2) : putdown : ?(delivered)), S,
                          unrecoverable(S1, bound(3)), none, V, 0, Ctx),
    V == holds.
% The robot has delivered; a drop... cannot happen (not holding).  The
% program left is nil, the goal holds: strong holds.  After the robot
% picked up again and dropped, nil still terminates (irrelevant), but
% where delivered no longer holds.
test(resumed_program_ends_where_p_holds) :-
    ctx(Ctx), after([pickup, go(r2), putdown], S, Ctx),
    check_at_monitor_call(strong, delivered, true, nil, S, no_exogenous, none, V, 0, Ctx),
    V == holds.
test(resumed_program_ends_where_p_fails) :-
    ctx(Ctx), after([pickup, go(r2), putdown, pickup, drop], S1, Ctx), after([pickup, go(r2), putdown], S, Ctx),
    check_at_monitor_call(weak, delivered, true, nil, S, irrelevant(S1), none, V, 0, Ctx),
    V == fails(no_execution).
test(recovered_program_is_the_plan_and_the_rest) :-
    ctx(Ctx), after([pickup, putdown], S1, Ctx), after([pickup], S, Ctx),
    check_at_monitor_call(strong, delivered, true, (go(r2) : putdown : ?(delivered)), S,
                          recovered(S1, [pickup], (pickup : go(r2) : putdown : ?(delivered)), true), none, V, 0, Ctx),
    V == holds.
% A witness is an execution found before: one that ends where P holds
% answers; one that ends elsewhere does not decide, the search does.
test(witness_ending_where_p_holds_answers_without_searching) :-
    % a made-up witness, for a program that really goes to r3: believed,
    % so it is the witness that answered, not a search
    ctx(Ctx), after([pickup], S, Ctx), after([pickup, go(r2)], S2, Ctx), after([pickup, go(r2), putdown], S3, Ctx),
    Prog = (go(r3) : putdown),
    Witness = witness(Prog, S, [], [step(putdown, S2, []), step(nil, S3, [])]),
    check_at_monitor_call(strong, delivered, true, Prog, S, no_exogenous, Witness, V, 0, Ctx),
    V == holds,
    check_at_monitor_call(strong, delivered, true, Prog, S, no_exogenous, none, Searched, 0, Ctx),
    Searched == fails(no_execution).
test(witness_ending_elsewhere_leaves_it_to_the_search) :-
    ctx(Ctx), after([pickup], S, Ctx), after([pickup, go(r3)], S2, Ctx), after([pickup, go(r3), putdown], S3, Ctx),
    Prog = ((go(r3) | go(r2)) : putdown),
    Witness = witness(Prog, S, [], [step(putdown, S2, []), step(nil, S3, [])]),
    check_at_monitor_call(strong, delivered, true, Prog, S, no_exogenous, Witness, V, 0, Ctx),
    V == holds.
test(system_is_not_a_property_of_calls) :-
    ctx(Ctx), after([pickup, drop], S1, Ctx), after([pickup], S, Ctx),
    check_at_monitor_call(system, delivered, true, (go(r2) : putdown), S, unrecoverable(S1, bound(3)), none, V, 0,
                          Ctx),
    V == holds.

:- end_tests(one_monitor_call).

:- begin_tests(verify_needs_the_native_store).

test(usage_error, [throws(error(golem_error(usage, _), _))]) :-
    ctx(Ctx),
    verify((pickup : go(r2) : putdown : ?(delivered)), [post(delivered)], _, Ctx).

:- end_tests(verify_needs_the_native_store).
