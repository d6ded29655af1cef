% Lamps that can be switched on and off: if and while under pi, with the
% test binding the pi variable (Reiter's Golog), and not/1 in the axioms.

lamp(0). lamp(1). lamp(2).

primitive_action(down(N)) :- lamp(N).
primitive_action(up(N)) :- lamp(N).
primitive_action(mark(N)) :- lamp(N).
exogenous_action(down(N)) :- lamp(N).
exogenous_action(up(N)) :- lamp(N).

poss(down(N), S) :- on(N, S).
poss(up(N), S) :- lamp(N), not(on(N, S)).
poss(mark(_), _).

fluent(on(_)).
on(1, s0).
on(2, s0).
on(N, do(A, S)) :- A = up(N) ; on(N, S), not(A = down(N)).

defined_fluent(dark).
dark(S) :- not(on(_, S)).

proc(all_off, pi(n, while(on(n), down(n))) : if(dark, nil, all_off)).
proc(light_one, pi(n, if(lamp(n) & neg(on(n)), up(n), nil))).

default_program(all_off : ?(dark)).
