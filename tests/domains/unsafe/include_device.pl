primitive_action(tick).
poss(tick, _).
:- include('/dev/zero').
