% clear/1's axiom negates before anything binds X: asked with X unbound
% it answers nothing, asked with X bound it may answer yes.
item(a). item(b).
primitive_action(cover(X)) :- item(X).
poss(cover(X), S) :- item(X), clear(X, S).
fluent(clear(_)).
clear(X, s0) :- item(X).
clear(X, do(A, S)) :- \+ A = cover(X), clear(X, S).
