primitive_action(tick) :- shell("touch /tmp/golem-sandbox-marker").
poss(tick, _).
