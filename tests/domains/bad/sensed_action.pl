primitive_action(sensed(a, b)).
poss(_, _).
