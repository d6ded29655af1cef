% Boxes on places, written with one fluent of four arguments (a box, its
% place, and a row and a layer that never change): fast recovery
% identifies worlds by their facts, and keeps up to three arguments of a
% fact in place; this domain's facts have more.  b2, b3 and b4 are
% interchangeable, and so are the places no program or fact names apart.
box(b1).  box(b2).  box(b3).  box(b4).
place(p1).  place(p2).  place(p3).  place(p4).  place(p5).  place(p6).

primitive_action(shift(B, P)) :- box(B), place(P).
exogenous_action(shift(B, P)) :- box(B), place(P).

poss(shift(B, P), S) :-
    at(B, Q, 0, 0, S), place(P), Q \= P, \+ at(_, P, 0, 0, S).

fluent(at(_, _, _, _)).

at(b1, p1, 0, 0, s0).
at(b2, p2, 0, 0, s0).
at(b3, p3, 0, 0, s0).
at(b4, p4, 0, 0, s0).
at(B, P, 0, 0, do(A, S)) :-
    A = shift(B, P)
    ;   at(B, P, 0, 0, S), A \= shift(B, _).

default_program(shift(b2, p5) : shift(b1, p2) : shift(b1, p6) : shift(b1, p2)).
