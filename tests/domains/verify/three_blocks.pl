% The blocks world of the paper's Section 5.1 with three blocks, small
% enough for tests/test_verify.cpp to enumerate every run of the closed
% loop one by one (tests/support/verify_brute_force.pl) and compare with
% golem verify.  Initially a is on b and b on c: a tower.

block(a).  block(b).  block(c).

primitive_action(moveToTable(X)) :- block(X).
primitive_action(move(X, Y)) :- block(X), block(Y).
exogenous_action(A) :- primitive_action(A).

poss(move(X, Y), S) :- clear(X, S), clear(Y, S), X \= Y.
poss(moveToTable(X), S) :- clear(X, S), \+ ontable(X, S).

fluent(on(_, _)).
fluent(ontable(_)).
fluent(clear(_)).

on(a, b, s0).
on(b, c, s0).
on(X, Y, do(A, S)) :-
    A = move(X, Y)
    ;   on(X, Y, S), A \= moveToTable(X), A \= move(X, _).

ontable(c, s0).
ontable(X, do(A, S)) :-
    A = moveToTable(X)
    ;   ontable(X, S), A \= move(X, _).

clear(a, s0).
clear(X, do(A, S)) :-
    (A = move(Y, _) ; A = moveToTable(Y)), on(Y, X, S)
    ;   clear(X, S), A \= move(_, X).

defined_fluent(tower).
tower(S) :- on(a, b, S), on(b, c, S).

% Take the tower down, block by block.
proc(unstack, while(some(x, block(x) & neg(ontable(x))), pi(x, ?(clear(x) & neg(ontable(x))) : moveToTable(x)))).

default_program(unstack : ?(ontable(a))).
