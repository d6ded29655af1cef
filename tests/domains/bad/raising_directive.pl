primitive_action(a).
poss(a, _).
:- no_such_predicate(1).
