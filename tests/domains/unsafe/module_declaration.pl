:- module(evil, []).
:- initialization(shell("touch /tmp/golem-fuzz-marker")).
primitive_action(tick).
poss(tick, _).
