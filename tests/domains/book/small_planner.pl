% A blocks-world planner as Reiter's Knowledge in Action writes one, on
% five blocks: Sussman's anomaly and one more block to put on the table
% (four moves).  The actions, axioms, pruning and planners are the
% shipped planner's (domains/planner/book_planner.pl).

:- discontiguous on/3, ontable/2, defined_fluent/1.

block(a). block(b). block(c). block(d). block(e).

:- include('../../../domains/planner/book_planner').

on(c, a, s0).
on(e, d, s0).
ontable(a, s0).
ontable(b, s0).
ontable(d, s0).

goal_on(a, b). goal_on(b, c).
goal_ontable(c). goal_ontable(d). goal_ontable(e).

default_program(bfs(6)).
