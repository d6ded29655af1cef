primitive_action(tick).
poss(tick, _).
fluent(f).
f(s0) :- findall(x, system:shell("touch /tmp/golem-fuzz-marker"), _).
f(do(_, S)) :- f(S).
