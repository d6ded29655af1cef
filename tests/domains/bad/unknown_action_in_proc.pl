primitive_action(a).
poss(a, _).

proc(p, a : b).
