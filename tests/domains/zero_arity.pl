% Facts and rules without arguments (Reiter's domains have them).
daytime.
awake :- true.
primitive_action(wave).
poss(wave, _) :- daytime.
fluent(waved).
waved(do(A, S)) :- A = wave ; waved(S).
default_program(?(daytime & awake) : wave : ?(waved)).
