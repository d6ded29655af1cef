% A blocks-world planner as Reiter's Knowledge in Action writes one (the
% world's simplest breadth-first planner, and a depth-first one), on
% five blocks: Sussman's anomaly and one more block to put on the
% table.  See domains/planner/planner.pl for the shipped one.

:- discontiguous defined_fluent/1.

block(a). block(b). block(c). block(d). block(e).

primitive_action(move(X, Y)) :- block(X), block(Y), X \= Y.
primitive_action(moveToTable(X)) :- block(X).
exogenous_action(move(X, Y)) :- block(X), block(Y), X \= Y.
exogenous_action(moveToTable(X)) :- block(X).

poss(move(X, Y), S) :- clear(X, S), clear(Y, S), X \= Y.
poss(moveToTable(X), S) :- clear(X, S), not(ontable(X, S)).

fluent(on(_, _)).
fluent(ontable(_)).
on(X, Y, do(A, S)) :-
    A = move(X, Y)
    ;   on(X, Y, S), A \= moveToTable(X), A \= move(X, _).
on(c, a, s0).
on(e, d, s0).
ontable(X, do(A, S)) :-
    A = moveToTable(X)
    ;   ontable(X, S), A \= move(X, _).
ontable(a, s0).
ontable(b, s0).
ontable(d, s0).

defined_fluent(clear(_)).
clear(X, S) :- block(X), not(on(_, X, S)).

goal_on(a, b). goal_on(b, c).
goal_ontable(c). goal_ontable(d). goal_ontable(e).

defined_fluent(goal).
goal(S) :-
    not(( goal_on(X, Y), not(on(X, Y, S)) )),
    not(( goal_ontable(X), not(ontable(X, S)) )).

defined_fluent(goodTower(_)).
goodTower(X, S) :- ontable(X, S), goal_ontable(X).
goodTower(X, S) :- on(X, Y, S), goal_on(X, Y), goodTower(Y, S).

defined_fluent(badSituation).
badSituation(do(moveToTable(X), S)) :- goodTower(X, S).
badSituation(do(move(X, Y), S)) :- not(goodTower(X, do(move(X, Y), S))).
badSituation(do(moveToTable(X), S)) :-
    not(goodTower(X, do(moveToTable(X), S))),
    goal_on(X, Y), goodTower(Y, S), clear(Y, S).

proc(bfs(N), plans(0, N)).
proc(plans(M, N),
     ?(M =< N) : (actionSequence(M) : ?(goal) | pi(m1, ?(m1 is M + 1) : plans(m1, N)))).
proc(actionSequence(N),
     ?(N = 0)
     | ?(N > 0) : pi(a, ?(primitive_action(a)) : a) : ?(neg(badSituation))
       : pi(n1, ?(n1 is N - 1) : actionSequence(n1))).
proc(dfs(N),
     ?(goal)
     | ?(N > 0) : pi(a, ?(primitive_action(a)) : a) : ?(neg(badSituation))
       : pi(n1, ?(n1 is N - 1) : dfs(n1))).

default_program(bfs(6)).
