primitive_action(raise).
poss(raise, _).
fluent(level(N)) :- N > 0.
level(1, s0).
level(N, do(_, S)) :- level(N, S).
