% A domain with ConGolog's interrupts_running fluent: stop_interrupts
% ends every interrupt (ConGolog, AIJ 2000: interrupts run while
% Interrupts_running holds).

primitive_action(tick).
primitive_action(stop_interrupts).

poss(tick, _).
poss(stop_interrupts, S) :- interrupts_running(S).

fluent(interrupts_running).
fluent(ticks(_)).

interrupts_running(s0).
interrupts_running(do(A, S)) :-
    interrupts_running(S), A \= stop_interrupts.

ticks(0, s0).
ticks(N, do(A, S)) :-
    ticks(M, S),
    (   A = tick -> N is M + 1 ; N = M ).

default_program(prioritized_interrupts([interrupt(ticks(2), stop_interrupts), interrupt(true, tick)])).
