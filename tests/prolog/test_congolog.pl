/*  Unit tests of ConGolog's constructs (AIJ 2000, Section 3), IndiGolog's
    search, and what the monitor guards (golem_guards), in plain swipl:

        swipl --on-error=status -g run_tests -t halt tests/prolog/test_congolog.pl

    The toy domain: a raises a counter, b lowers it (possible above 0),
    put(X) puts an item down, the exogenous drop(X) takes it away.
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/golem/domain').
:- use_module('../../prolog/golem/context').
:- use_module('../../prolog/golem/transitions').
:- use_module('../../prolog/golem/interpreters').
:- use_module('../../prolog/golem/monitor').
:- use_module('../../prolog/golem/guards').
:- use_module('../../prolog/golem/ground_memo').
:- use_module('../../prolog/golem/programs').
:- use_module('../../prolog/golem/conditions').

:- prolog_load_context(directory, Dir),
   directory_file_path(Dir, '../domains/toy.pl', Toy),
   load_domain(Toy, congolog_toy, _),
   directory_file_path(Dir, '../../domains/coffee_robot/coffee_robot.pl', Coffee),
   load_domain(Coffee, congolog_coffee, _),
   directory_file_path(Dir, '../domains/congolog/stoppable.pl', Stoppable),
   load_domain(Stoppable, congolog_stoppable, _),
   directory_file_path(Dir, '../domains/congolog/procedure_rules.pl', Rules),
   load_domain(Rules, congolog_rules, _).

ctx(C) :- ctx([], C).
ctx(Options, C) :- golem_context([domain(congolog_toy)|Options], C).

steps(Prog, S, Steps) :-
    ctx(C),
    findall(P-S1, trans(Prog, S, P, S1, C), Steps).

%   N committed steps of the brave interpreter, the situation they reach.
run_steps(0, _, S, S) :- !.
run_steps(N, Prog, S, Sn) :-
    ctx([mode(brave)], C),
    once(trans(Prog, S, Prog1, S1, C)),
    N1 is N - 1,
    run_steps(N1, Prog1, S1, Sn).

:- begin_tests(conc).

test(either_branch_steps_the_first_s_steps_first) :-
    steps(conc(a, put(x1)), s0, Steps),
    Steps == [conc(nil, put(x1))-do(a, s0), conc(a, nil)-do(put(x1), s0)].
test(final_when_both_branches_are, [nondet]) :-
    ctx(C),
    final(conc(nil, star(a)), s0, C),
    \+ final(conc(nil, a), s0, C),
    \+ final(conc(a, nil), s0, C).
test(every_interleaving_is_an_execution) :-
    ctx(C),
    findall(S, offline(conc(a : a, put(x1)), s0, S, C), Ss),
    Ss == [do(put(x1), do(a, do(a, s0))), do(a, do(put(x1), do(a, s0))), do(a, do(a, do(put(x1), s0)))].

:- end_tests(conc).

:- begin_tests(pconc).

test(the_second_branch_steps_only_when_the_first_cannot) :-
    steps(pconc(b, put(x1)), s0, Blocked),          % b is impossible at 0
    Blocked == [pconc(b, nil)-do(put(x1), s0)],
    steps(pconc(a, put(x1)), s0, Free),
    Free == [pconc(nil, put(x1))-do(a, s0)].
test(all_of_the_first_branch_s_steps) :-
    steps(pconc((a | put(x1)), put(x2)), s0, Steps),
    Steps == [pconc(nil, put(x2))-do(a, s0), pconc(nil, put(x2))-do(put(x1), s0)].
test(final_when_both_branches_are, [nondet]) :-
    ctx(C),
    final(pconc(nil, nil), s0, C),
    \+ final(pconc(nil, a), s0, C).

:- end_tests(pconc).

:- begin_tests(iconc).

test(a_step_starts_one_more_copy) :-
    steps(iconc(a), s0, Steps),
    Steps == [conc(nil, iconc(a))-do(a, s0)].
test(always_final, [nondet]) :-
    ctx(C),
    final(iconc(b), s0, C).                         % b is not even possible
test(copies_interleave) :-
    % The second copy cannot put x1 again (it is down): it puts x2.
    run_steps(2, iconc(put(x1) | put(x2)), s0, S),
    S == do(put(x2), do(put(x1), s0)).

:- end_tests(iconc).

:- begin_tests(interrupts).

test(fires_when_its_condition_holds) :-
    steps(interrupt(count(0), a), s0, [_-S1]),
    S1 == do(a, s0),
    steps(interrupt(count(5), a), s0, []).
test(never_final) :-
    ctx(C),
    \+ final(interrupt(true, a), s0, C),
    \+ final(interrupt(x, has(x), a), s0, C).
test(with_a_variable_its_first_step_is_the_test_that_binds_it) :-
    steps(interrupt(x, has(x), b), do(put(x2), s0), [P-S1]),
    S1 == do(put(x2), s0),
    P = ((nil : b) : while(true, _)).
test(repeats_after_its_body_ends) :-
    run_steps(3, interrupt(true, a), s0, S),
    S == do(a, do(a, do(a, s0))).
test(prioritized_in_order) :-
    % count 0: the first interrupt cannot fire, the second does (a); at
    % count 1 the first one fires (b); back at 0 the second again.
    run_steps(3, prioritized_interrupts([interrupt(count(1), b), interrupt(true, a)]), s0, S),
    S == do(a, do(b, do(a, s0))).
test(a_lower_one_resumes_its_body_when_the_higher_one_s_condition_ends) :-
    % The lower interrupt's body is a : put(x2).  After its a, count 1
    % fires the higher one (b); then the lower one goes on with put(x2).
    Is = [interrupt(count(1), b), interrupt(neg(has(x2)), a : put(x2))],
    run_steps(3, prioritized_interrupts(Is), s0, S),
    S == do(put(x2), do(b, do(a, s0))).
test(the_domain_s_interrupts_running_fluent_stops_them, [nondet]) :-
    % tick twice, then the first interrupt stops all of them: the
    % program is final, as ConGolog's interrupts are once the fluent is
    % false (while(interrupts_running, ...) ends).
    golem_context([domain(congolog_stoppable)], C),
    congolog_stoppable:default_program(P),
    findall(S, offline(P, s0, S, C), [S1|_]),
    S1 == do(stop_interrupts, do(tick, do(tick, s0))),
    \+ final(P, s0, C).
test(printed_and_checked_as_a_list_of_programs) :-
    check_program(prioritized_interrupts([interrupt(x, has(x), b), interrupt(true, a)]), congolog_toy, robot),
    program_text(prioritized_interrupts([interrupt(true, a : b)]), Text),
    Text == "prioritized_interrupts([interrupt(true,a : b)])".
test(an_unknown_action_in_the_list_is_refused, [throws(error(golem_error(program, _), _))]) :-
    check_program(prioritized_interrupts([interrupt(true, fly)]), congolog_toy, robot).

:- end_tests(interrupts).

:- begin_tests(search).

test(refuses_a_step_whose_rest_cannot_terminate) :-
    steps((a | put(x1)) : ?(has(x1)), s0, Plain),
    length(Plain, 2),
    steps(search((a | put(x1)) : ?(has(x1))), s0, Searched),
    Searched == [search(nil : ?(has(x1)))-do(put(x1), s0)],
    steps(search(a : b : b), s0, []).
test(final_when_its_body_is, [nondet]) :-
    ctx(C),
    final(search(star(a)), s0, C),
    \+ final(search(a), s0, C).

:- end_tests(search).

% ConGolog's synchronized if and while (AIJ 2000, Section 3), written as
% published, for ground conditions:
%   Trans(if C then P1 else P2, s, d, s') == C[s] & Trans(P1, s, d, s') v
%                                           -C[s] & Trans(P2, s, d, s')
%   Final(if C then P1 else P2, s) == C[s] & Final(P1, s) v -C[s] & Final(P2, s)
%   Trans(while C do P, s, d, s') == exists g. d = (g ; while C do P) &
%                                    C[s] & Trans(P, s, g, s')
%   Final(while C do P, s) == -C[s] v Final(P, s)
published_trans(if(C, P1, P2), S, P, S1, Ctx) :-
    (   holds(C, S, Ctx), trans(P1, S, P, S1, Ctx)
    ;   \+ holds(C, S, Ctx), trans(P2, S, P, S1, Ctx)
    ).
published_trans(while(C, P), S, G : while(C, P), S1, Ctx) :-
    holds(C, S, Ctx),
    trans(P, S, G, S1, Ctx).
published_final(if(C, P1, P2), S, Ctx) :-
    (   holds(C, S, Ctx), final(P1, S, Ctx)
    ;   \+ holds(C, S, Ctx), final(P2, S, Ctx)
    ).
published_final(while(C, P), S, Ctx) :-
    (   \+ holds(C, S, Ctx)
    ;   final(P, S, Ctx)
    ).

:- begin_tests(synchronized_if_and_while).

test(golem_s_if_and_while_are_congolog_s) :-
    ctx(Ctx),
    forall(( member(C, [count(0), count(1), has(x1), neg(has(x1)), true]),
             member(S, [s0, do(a, s0), do(put(x1), s0), do(put(x1), do(a, s0))]),
             member(Prog, [if(C, a, put(x2)), if(C, nil, b), if(C, put(x1) : a, nil), while(C, a), while(C, b),
                           while(C, star(a))])
           ),
           ( findall(P-S1, trans(Prog, S, P, S1, Ctx), Golem),
             findall(P-S1, published_trans(Prog, S, P, S1, Ctx), Published),
             assertion(Golem == Published),
             ( final(Prog, S, Ctx) -> F1 = true ; F1 = false ),
             ( published_final(Prog, S, Ctx) -> F2 = true ; F2 = false ),
             assertion(F1 == F2) )).

:- end_tests(synchronized_if_and_while).

:- begin_tests(guards).

test(a_program_without_search_blocks_is_guarded_whole) :-
    ctx(C),
    guards(conc(a : b, put(x1)), s0, whole, C).
test(search_blocks_in_progress) :-
    ctx(C),
    guards(conc(search(a : b), put(x1) : search(b)), s0, G1, C),
    G1 == blocks([[1]-(a : b)]),                     % put(x1) is not final
    guards(nil : search(b), s0, G2, C),
    G2 == blocks([[2]-b]),                           % next once nil is done
    guards(while(true, search(a)), s0, G3, C),
    G3 == blocks([]).                                % not started
test(a_search_block_in_a_procedure_counts) :-
    golem_context([domain(congolog_coffee)], C),
    has_search_block(star(coffee_robot), C),         % through the procedure's body
    \+ has_search_block(serve(o1) : wait, C).
test(what_the_procedures_reach_is_noted_as_the_domain_loads) :-
    procedure_constructs(congolog_coffee, Coffee),
    Coffee == [search_block, interrupts],
    congolog_coffee:'$golem_procedure_constructs'(Coffee),
    procedure_constructs(congolog_toy, Toy),
    Toy == [],
    congolog_toy:'$golem_procedure_constructs'(Toy).
test(a_procedure_written_as_a_rule_is_looked_into_with_the_arguments_of_its_call) :-
    congolog_rules:'$golem_procedure_constructs'(Kinds),
    Kinds == [search_block, interrupts],             % a rule: only a call's arguments tell
    golem_context([domain(congolog_rules)], C),
    has_search_block(both, C),                       % both calls tidy(1)
    has_search_block(tidy(1), C),
    \+ has_search_block(tidy(0), C).
test(where_no_procedure_has_a_search_block_the_program_alone_is_looked_into) :-
    ctx(C),
    has_search_block(a : conc(b, search(a)), C),
    has_search_block(while(true, search(a)), C),
    \+ has_search_block(a : conc(b, put(x1)), C),
    has_interrupts(a : prioritized_interrupts([interrupt(true, a)]), C),
    \+ has_interrupts(a : b, C).
test(the_kept_answers_of_the_program_walk_are_the_walks) :-
    % golem_ground_memo keeps them; asked twice, from a table emptied
    ctx(C),
    forget_memo_answers,
    forall(( member(Prog, [a : conc(b, search(a)), while(true, search(a)), a : conc(b, put(x1)),
                           pi(x, put(x) : search(put(x))), conc(search(?(has(_))), a), star(put(_))]),
             member(Kind, [search_block, interrupts]) ),
           ( (   golem_guards:reachable(Kind, [Prog], no_procedures, []) -> Walk = true ; Walk = false ),
             (   golem_guards:reaches(Kind, Prog, C) -> First = true ; First = false ),
             (   golem_guards:reaches(Kind, Prog, C) -> Second = true ; Second = false ),
             Walk-First == First-Second )).
test(a_disturbance_is_judged_and_repaired_inside_its_search_block, [nondet]) :-
    ctx([mode(brave)], C),
    Prog = conc(search(?(has(x1))), a),
    monitor_exogenous(drop(x1), Prog, do(put(x1), s0), Outcome, C),
    Outcome == recovered(do(drop(x1), do(put(x1), s0)), [put(x1)],
                         conc(search(put(x1) : ?(has(x1))), a), true).
test(without_search_blocks_the_plan_prefixes_the_whole_program, [nondet]) :-
    ctx([mode(brave)], C),
    monitor_exogenous(drop(x1), conc(?(has(x1)), a), do(put(x1), s0), Outcome, C),
    Outcome == recovered(do(drop(x1), do(put(x1), s0)), [put(x1)], put(x1) : conc(?(has(x1)), a), true).
test(a_program_that_never_ends_is_judged_by_its_blocks_alone) :-
    ctx(C),
    Prog = conc(search(put(x2)), interrupt(true, a)),   % never final
    monitor_exogenous(a, Prog, s0, Outcome, C),
    Outcome == irrelevant(do(a, s0)).
test(with_search_blocks_the_cautious_interpreter_steps_as_the_brave_one) :-
    % At count 1 the first branch's a leaves the block's ?(count(1)) no
    % way to hold.  Both interpreters take it (the block is not the
    % whole program's caution); the monitor then repairs the block.
    S = do(a, s0),
    Prog = conc((a | put(x1)), search(put(x2) : ?(count(1)))),
    forall(member(Mode, [brave, cautious]),
           ( ctx([mode(Mode)], C),
             online_step(Prog, S, none, _, S1, _, C),
             S1 == do(a, S) )).
test(a_block_another_branch_broke_is_repaired_with_nothing_exogenous, [nondet]) :-
    ctx(C),
    S = do(a, do(a, s0)),                            % count 2, after the first branch's a
    Prog = conc(nil, search(put(x2) : ?(count(1)))),
    monitor_exogenous(noOp, Prog, S, Outcome, C),
    Outcome == recovered(S, [b], conc(nil, search(b : put(x2) : ?(count(1)))), true).
test(with_nothing_exogenous_and_no_block_broken_nothing_happens, [nondet]) :-
    ctx(C),
    monitor_exogenous(noOp, conc(nil, search(put(x2))), s0, Outcome, C),
    Outcome == no_exogenous.

:- end_tests(guards).
