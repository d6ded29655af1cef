% lit/1's axiom asks about a situation other than its predecessor.
lamp(l1).
primitive_action(toggle(L)) :- lamp(L).
primitive_action(wait).
poss(_, _).
fluent(lit(_)).
lit(_, s0) :- fail.
lit(L, do(A, S)) :- A = toggle(L), \+ lit(L, do(wait, S)).
