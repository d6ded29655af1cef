primitive_action(A) :- primitive_action(A).
poss(_, _).
