% The planner of Reiter's Knowledge in Action (Chapter 10) on a blocks
% world: the actions and their axioms, the goal and the book's pruning,
% and the world's simplest breadth-first planner with a depth-first one.
% A domain includes this and gives its blocks (block/1), its initial
% situation (on/3 and ontable/2 for s0) and its goal (goal_on/2,
% goal_ontable/1); it declares on/3, ontable/2 and defined_fluent/1
% discontiguous, since their clauses are in both files.
%
% Everything here is plain Prolog in the book's idioms: arithmetic in
% tests, "any primitive action" as pi(a, ?(primitive_action(a)) : a),
% do(A, S) patterns in the heads of badSituation/1, and not/1.

primitive_action(move(X, Y)) :- block(X), block(Y), X \= Y.
primitive_action(moveToTable(X)) :- block(X).

exogenous_action(move(X, Y)) :- block(X), block(Y), X \= Y.
exogenous_action(moveToTable(X)) :- block(X).

poss(move(X, Y), S) :- clear(X, S), clear(Y, S), X \= Y.
poss(moveToTable(X), S) :- clear(X, S), not(ontable(X, S)).

fluent(on(_, _)).
fluent(ontable(_)).

% Successor-state axioms, as in the book.
on(X, Y, do(A, S)) :-
    A = move(X, Y)
    ;   on(X, Y, S), A \= moveToTable(X), A \= move(X, _).
ontable(X, do(A, S)) :-
    A = moveToTable(X)
    ;   ontable(X, S), A \= move(X, _).

defined_fluent(clear(_)).
clear(X, S) :- block(X), not(on(_, X, S)).

defined_fluent(goal).
goal(S) :-
    not(( goal_on(X, Y), not(on(X, Y, S)) )),
    not(( goal_ontable(X), not(ontable(X, S)) )).

% A good tower: its bottom is where the goal wants it, and every block
% on it is on the block the goal says.
defined_fluent(goodTower(_)).
goodTower(X, S) :- ontable(X, S), goal_ontable(X).
goodTower(X, S) :- on(X, Y, S), goal_on(X, Y), goodTower(Y, S).

% The book's pruning: never break a good tower, never build a bad one,
% and do not put a block on the table when it could go onto its goal
% block at once.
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
