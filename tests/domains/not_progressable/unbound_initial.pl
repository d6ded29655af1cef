% at/1 holds initially of everything: its atoms are not ground.
primitive_action(go).
poss(go, _).
fluent(at(_)).
at(_, s0).
at(X, do(_, S)) :- at(X, S).
