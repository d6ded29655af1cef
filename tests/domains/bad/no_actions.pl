% No primitive actions.
poss(a, _).
