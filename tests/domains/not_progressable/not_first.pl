% clear/1's axiom is negation_first.pl's with not/1 for \+: the same
% negation before anything binds X, so native must be refused the same.
item(a). item(b).
primitive_action(cover(X)) :- item(X).
poss(cover(X), S) :- item(X), clear(X, S).
fluent(clear(_)).
clear(X, s0) :- item(X).
clear(X, do(A, S)) :- not(A = cover(X)), clear(X, S).
