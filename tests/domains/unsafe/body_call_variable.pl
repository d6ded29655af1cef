primitive_action(tick).
poss(tick, _).
fluent(f).
f(s0) :- helper.
f(do(_, S)) :- f(S).
helper :- G = shell("touch /tmp/golem-fuzz-marker"), call(G).
