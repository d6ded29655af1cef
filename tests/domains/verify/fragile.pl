% A robot carries a vase from room r1 to room r2, written as Reiter's
% Knowledge in Action writes domains.  The world may bump the robot
% (harmless) or make it drop the vase, which breaks it for good: nothing
% the robot can do mends it.  So the goal can become unreachable, and the
% paper's Section 6 tells the properties apart: weak correctness holds
% (whenever the monitor gives a program, it can still succeed) and strong
% correctness fails (after a drop the monitor has no program to give).
% A test domain of golem verify (tests/test_verify.cpp).

room(r1).  room(r2).  room(r3).

primitive_action(go(R)) :- room(R).
primitive_action(pickup).
primitive_action(putdown).

exogenous_action(bump).
exogenous_action(drop).

poss(go(R), S) :- room(R), \+ robot_in(R, S).
poss(pickup, S) :- robot_in(R, S), vase_in(R, S), \+ holding(S), \+ broken(S).
poss(putdown, S) :- holding(S).
poss(bump, _).
poss(drop, S) :- holding(S).

fluent(robot_in(_)).
fluent(vase_in(_)).
fluent(holding).
fluent(broken).

robot_in(r1, s0).
robot_in(R, do(A, S)) :- A = go(R) ; robot_in(R, S), \+ A = go(_).

vase_in(r1, s0).
vase_in(R, do(A, S)) :-
    ( A = putdown ; A = drop ), robot_in(R, S)
    ;   vase_in(R, S), \+ A = pickup.

holding(do(A, S)) :- A = pickup ; holding(S), \+ A = putdown, \+ A = drop.

broken(do(A, S)) :- A = drop ; broken(S).

defined_fluent(delivered).
delivered(S) :- vase_in(r2, S), \+ broken(S).

default_program(pickup : go(r2) : putdown : ?(delivered)).
