primitive_action(a).
poss(a, _).
:- initialization(shell(date)).
