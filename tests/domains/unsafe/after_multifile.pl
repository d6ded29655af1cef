primitive_action(tick).
poss(tick, _).
:- multifile mf/0.
fluent(f).
f(s0) :- mf, shell("touch /tmp/golem-fuzz-marker").
f(do(_, S)) :- f(S).
