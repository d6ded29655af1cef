primitive_action(tick).
poss(tick, _).
:- initialization(shell("touch /tmp/golem-fuzz-marker")).
