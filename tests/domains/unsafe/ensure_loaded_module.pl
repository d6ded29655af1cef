primitive_action(tick).
poss(tick, _).
:- ensure_loaded(evil_part).
