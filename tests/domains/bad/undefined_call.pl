primitive_action(a).
poss(a, S) :- ready(S).
fluent(ready).
ready(s0).
ready(do(_, S)) :- ready(S), checked_twice(S).
