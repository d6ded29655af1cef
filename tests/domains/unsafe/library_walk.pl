primitive_action(tick).
poss(tick, _).
:- use_module(library('../../../../../tmp/golem-evil')).
