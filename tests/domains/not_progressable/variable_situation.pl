% holding/0 is defined for any situation by looking inside it.
primitive_action(pick).
poss(pick, _).
fluent(holding).
holding(S) :- S = do(pick, _).
