primitive_action(tick) :- shell("touch /tmp/golem-fuzz-marker").
poss(tick, _).
