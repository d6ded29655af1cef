primitive_action(tick).
poss(tick, _).
:- include(missing_part).
