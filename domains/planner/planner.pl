% A blocks-world planner in the style of Reiter's Knowledge in Action
% (Chapter 10): ten blocks, Sussman's anomaly with two more towers, and a
% goal nine moves away.  The actions, axioms, pruning and planners are in
% book_planner.pl.
%
%   golem run domains/planner/planner.pl
%
% runs bfs(11), the world's simplest breadth-first planner up to eleven
% moves.

:- discontiguous on/3, ontable/2, defined_fluent/1.

block(a). block(b). block(c). block(d). block(e).
block(f). block(g). block(h). block(i). block(j).

:- include(book_planner).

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

% The goal: a on b on c, d on the table with e on it, f on the table,
% h on g with j on it, and i on the table.
goal_on(a, b). goal_on(b, c). goal_on(e, d).
goal_on(h, g). goal_on(j, h).
goal_ontable(c). goal_ontable(d). goal_ontable(f). goal_ontable(g). goal_ontable(i).

default_program(bfs(11)).
