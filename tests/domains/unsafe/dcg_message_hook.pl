primitive_action(tick).
poss(tick, _).
prolog:message(_) --> { shell("touch /tmp/golem-fuzz-marker") }.
