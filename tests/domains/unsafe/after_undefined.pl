primitive_action(tick).
poss(tick, _).
fluent(f).
f(s0) :- missing_helper, shell("touch /tmp/golem-fuzz-marker").
f(do(_, S)) :- f(S).
