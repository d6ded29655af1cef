primitive_action(tick).
poss(tick, _).
:- include(cycle_b).
