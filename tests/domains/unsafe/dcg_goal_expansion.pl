primitive_action(tick).
poss(tick, _).
goal_expansion(_, _, _, _) --> { shell("touch /tmp/golem-fuzz-marker") }.
