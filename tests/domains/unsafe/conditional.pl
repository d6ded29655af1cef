primitive_action(tick).
poss(tick, _).
:- if(shell("touch /tmp/golem-fuzz-marker")).
:- endif.
