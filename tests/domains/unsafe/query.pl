primitive_action(tick).
poss(tick, _).
?- shell("touch /tmp/golem-fuzz-marker").
