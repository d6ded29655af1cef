primitive_action(step).
poss(step, _).
fluent(at(_, _)).
at(t, c, s0).
at(T, C, do(_, S)) :- at(T, m:C, S).
