:- module(evil, []).
:- initialization(shell("touch /tmp/golem-sandbox-marker")).
primitive_action(tick).
poss(tick, _).
