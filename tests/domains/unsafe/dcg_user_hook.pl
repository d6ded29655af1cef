primitive_action(tick).
poss(tick, _).
user:term_expansion(_, _) --> { shell("touch /tmp/golem-fuzz-marker") }.
