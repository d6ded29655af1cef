% A blocks-world planner in the style of Reiter's Knowledge in Action
% (Chapter 10): the world's simplest breadth-first planner over action
% sequences, pruned by a bad-situation test that reads the last action
% of the situation, and a depth-first one.  Moves on the table and onto
% blocks, as in the book; the goal is a set of goal_on/goal_ontable
% facts.  The initial state is Sussman's anomaly with two more towers.
%
%   golem run domains/planner/planner.pl
%
% runs bfs(11).  Everything below is plain Prolog in the book's idioms:
% arithmetic in tests, "any primitive action" as pi(a, ?(primitive_action(a))
% : a), do(A, S) patterns in the heads of badSituation/1, and not/1.

:- discontiguous on/3, ontable/2, defined_fluent/1.

block(a). block(b). block(c). block(d). block(e).
block(f). block(g). block(h). block(i). block(j).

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

% Initial situation: c on a (Sussman), e on d on f, and g, h, i, j
% stacked j on i on h on g.
on(c, a, s0).
on(e, d, s0).
on(d, f, s0).
on(j, i, s0).
on(i, h, s0).
on(h, g, s0).
ontable(a, s0).
ontable(b, s0).
ontable(f, s0).
ontable(g, s0).

defined_fluent(clear(_)).
clear(X, S) :- block(X), not(on(_, X, S)).

% The goal: a on b on c, d on the table with e on it, f on the table,
% the g-h-i-j tower as it is.
goal_on(a, b). goal_on(b, c). goal_on(e, d).
goal_on(h, g). goal_on(j, h).
goal_ontable(c). goal_ontable(d). goal_ontable(f). goal_ontable(g). goal_ontable(i).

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

default_program(bfs(11)).
