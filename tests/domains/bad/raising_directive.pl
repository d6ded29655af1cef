primitive_action(a).
poss(a, _).
:- op(foo, xfx, bar).
