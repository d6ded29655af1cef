% A domain whose precondition raises when it is evaluated.
primitive_action(a).
poss(a, _) :- X is foo + 1, X > 0.
