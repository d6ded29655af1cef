primitive_action(a).
poss(a, _).
fluent(on(_, _)).
