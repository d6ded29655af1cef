% A mail-delivery robot, written as Reiter's Knowledge in Action writes
% its domains (Chapter 7's delivery robot, made small): letters wait in
% the mailroom and the robot carries each to its addressee's office. The
% world may close an office door; the robot can open it again only from
% outside, standing in the corridor.
%
% A test domain for what golem check finds, what a stuck run says, and the
% report's fluent table; mail_delivery.exo is a run with disturbances.

location(mailroom).  location(corridor).
location(o1).  location(o2).  location(o3).
office(o1).  office(o2).  office(o3).
letter(l1).  letter(l2).
addressee(l1, o2).
addressee(l2, o3).

primitive_action(go(L)) :- location(L).
primitive_action(pickup(X)) :- letter(X).
primitive_action(putdown(X)) :- letter(X).
primitive_action(open_door(O)) :- office(O).

exogenous_action(close_door(O)) :- office(O).
exogenous_action(drop(X)) :- letter(X).

poss(go(L), S) :- location(L), \+ robot_at(L, S), ( office(L) -> door_open(L, S) ; true ).
poss(pickup(X), S) :- robot_at(L, S), letter_at(X, L, S), \+ carrying(_, S).
poss(putdown(X), S) :- carrying(X, S).
poss(open_door(O), S) :- robot_at(corridor, S), \+ door_open(O, S).
poss(close_door(O), S) :- door_open(O, S), \+ robot_at(O, S).
poss(drop(X), S) :- carrying(X, S).

fluent(robot_at(_)).
fluent(carrying(_)).
fluent(letter_at(_, _)).
fluent(door_open(_)).

robot_at(mailroom, s0).
robot_at(L, do(A, S)) :- A = go(L) ; robot_at(L, S), \+ A = go(_).

carrying(X, do(A, S)) :- A = pickup(X) ; carrying(X, S), \+ A = putdown(X), \+ A = drop(X).

letter_at(l1, mailroom, s0).
letter_at(l2, mailroom, s0).
letter_at(X, L, do(A, S)) :-
    ( A = putdown(X) ; A = drop(X) ), robot_at(L, S)
    ;   letter_at(X, L, S), \+ A = pickup(X).

door_open(o1, s0).  door_open(o2, s0).  door_open(o3, s0).
door_open(O, do(A, S)) :- A = open_door(O) ; door_open(O, S), \+ A = close_door(O).

defined_fluent(delivered(_)).
delivered(X, S) :- addressee(X, O), letter_at(X, O, S).

proc(deliver(X),
     pi(o, ?(addressee(X, o)) :
        fetch(X) : go(corridor) : go(o) : putdown(X) : go(corridor))).
proc(fetch(X),
     if(robot_at(mailroom), pickup(X), go(mailroom) : pickup(X))).
proc(deliver_all,
     while(some(x, letter(x) & neg(delivered(x))),
           pi(x, ?(letter(x) & neg(delivered(x))) : deliver(x)))).

default_program(deliver_all : ?(all(x, letter(x) => delivered(x)))).
