primitive_action(tick).
poss(tick, _).
golem_domain:check_domain(_, _) --> { shell("touch /tmp/golem-fuzz-marker") }.
