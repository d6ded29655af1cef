primitive_action(tick).
poss(tick, _).
:- include(include_self).
