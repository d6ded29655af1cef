% Tokens on a line of cells c0 .. c10; a token steps to a free neighbour,
% and the world may throw one onto any free cell.  The program walks t1
% from c0 to c4 one step at a time, and ends with the blockers t2 and t3
% (interchangeable) back on c9 and c10.  A throw of t1 far from its path,
% or of a blocker away from home, needs a recovery of several steps:
% fast recovery is compared with the listing on deep recoveries here.
token(t1).  token(t2).  token(t3).
cell(c0).  cell(c1).  cell(c2).  cell(c3).  cell(c4).  cell(c5).  cell(c6).  cell(c7).  cell(c8).
cell(c9).  cell(c10).
next(c0, c1).  next(c1, c2).  next(c2, c3).  next(c3, c4).  next(c4, c5).  next(c5, c6).
next(c6, c7).  next(c7, c8).  next(c8, c9).  next(c9, c10).
adjacent(X, Y) :- next(X, Y) ; next(Y, X).

primitive_action(step(T, C)) :- token(T), cell(C).
exogenous_action(step(T, C)) :- token(T), cell(C).
exogenous_action(throw(T, C)) :- token(T), cell(C).

poss(step(T, C), S) :- at(T, D, S), adjacent(D, C), \+ at(_, C, S).
poss(throw(T, C), S) :- token(T), cell(C), \+ at(_, C, S).

fluent(at(_, _)).

at(t1, c0, s0).
at(t2, c9, s0).
at(t3, c10, s0).
at(T, C, do(A, S)) :-
    ( A = step(T, C) ; A = throw(T, C) )
    ;   at(T, C, S), A \= step(T, _), A \= throw(T, _).

defined_fluent(home).
home(S) :- at(t1, c4, S), at(B, c9, S), B \= t1, at(C, c10, S), C \= t1.

default_program(step(t1, c1) : step(t1, c2) : step(t1, c3) : step(t1, c4) : ?(home)).
