primitive_action(go(X)) :- place(X).
place(a). place(b).
poss(go(X), S) :- \+ at(X, S).
fluent(at(_)).
at(a, s0).
at(X, do(A, S)) :- A = go(X) ; at(X, S), A \= go(_).
proc(tour, go(b) : go(a)).
