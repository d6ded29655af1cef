% A precondition that compares the situation with == : native situations
% are not do/2 terms, so this domain runs with regression only.
item(a).
primitive_action(touch(X)) :- item(X).
poss(touch(X), S) :- item(X), \+ S == do(touch(X), s0).
fluent(touched(_)).
touched(X, do(A, S)) :- A = touch(X) ; touched(X, S).
