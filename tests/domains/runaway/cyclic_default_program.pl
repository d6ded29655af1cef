% default_program/1 by a rule that builds a cyclic term: checking it must end.
primitive_action(tick).
poss(tick, _).
default_program(P) :- P = (tick : P).
