primitive_action(tick).
poss(tick, _).
fluent(f).
f(s0) :- open("/tmp/golem-fuzz-marker", write, S), close(S).
f(do(_, S)) :- f(S).
