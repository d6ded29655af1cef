% A domain file with a syntax error on line 3.
primitive_action(a).
poss(a, _) :- .
