% A coffee-delivery robot, a reactive program under the execution
% monitor: ConGolog's prioritized interrupts (De Giacomo, Lesperance &
% Levesque, AIJ 2000) with IndiGolog's search blocks around each task.
%
%   golem run domains/coffee_robot/coffee_robot.pl --exo domains/coffee_robot/coffee_robot.exo --max-steps 16
%
% The robot serves coffee to offices that ask for it, recharges when its
% battery runs low (which comes first), and otherwise waits.  The world
% asks for coffee, drains the battery and closes office doors.  The
% program never ends; each task is a search block, which the monitor
% guards: a door closed on the way to an office makes that delivery's
% rest impossible, and the monitor prefixes the shortest repair to it,
% while the interrupts go on reacting (docs/design.md, "Programs that
% never end").
%
% A plain domain file, in the style of Reiter's Knowledge in Action:
% precondition and successor-state axioms with the situation last.
% Order is semantics: recovery tries actions, and pi tries offices, in
% the order they are declared here.

% ---------------------------------------------------------------------------
% Places (situation independent).

office(o1).  office(o2).  office(o3).

place(kitchen).
place(dock).
place(O) :- office(O).

% ---------------------------------------------------------------------------
% Actions, in the order recovery enumerates them.

primitive_action(go(P)) :- place(P).
primitive_action(open_door(O)) :- office(O).
primitive_action(pickup_coffee).
primitive_action(give_coffee(O)) :- office(O).
primitive_action(charge).
primitive_action(wait).

exogenous_action(request_coffee(O)) :- office(O).
exogenous_action(battery_drop).
exogenous_action(close_door(O)) :- office(O).

% ---------------------------------------------------------------------------
% Action precondition axioms.

poss(go(P), S) :- place(P), \+ at(P, S), \+ closed_office(P, S).
poss(open_door(O), S) :- office(O), \+ door_open(O, S).
poss(pickup_coffee, S) :- at(kitchen, S), \+ holding_coffee(S).
poss(give_coffee(O), S) :- at(O, S), holding_coffee(S), request(O, S).
poss(charge, S) :- at(dock, S), battery_low(S).
poss(wait, _).

poss(request_coffee(O), S) :- office(O), \+ request(O, S).
poss(battery_drop, S) :- \+ battery_low(S).
poss(close_door(O), S) :- door_open(O, S).

closed_office(P, S) :- office(P), \+ door_open(P, S).

% ---------------------------------------------------------------------------
% Fluents and their successor-state axioms.

fluent(at(_)).
fluent(holding_coffee).
fluent(request(_)).
fluent(battery_low).
fluent(door_open(_)).

% golem report draws the robot in the place where it is.
drawing(places(at)).

at(dock, s0).
at(P, do(A, S)) :-
    A = go(P)
    ;   at(P, S), A \= go(_).

holding_coffee(do(A, S)) :-
    A = pickup_coffee
    ;   holding_coffee(S), A \= give_coffee(_).

request(O, do(A, S)) :-
    A = request_coffee(O)
    ;   request(O, S), A \= give_coffee(O).

battery_low(do(A, S)) :-
    A = battery_drop
    ;   battery_low(S), A \= charge.

door_open(O, s0) :- office(O).
door_open(O, do(A, S)) :-
    A = open_door(O)
    ;   door_open(O, S), A \= close_door(O).

% ---------------------------------------------------------------------------
% Procedures.

% Go to P unless the robot is there already.
proc(go_to(P), if(at(P), nil, go(P))).

% Open O's door unless it is open.
proc(open_if_closed(O), if(door_open(O), nil, open_door(O))).

% One delivery, from wherever the robot is: the door is seen to first, so
% that a delivery can start whatever the doors are; a door that closes
% once it is under way is a disturbance of the task in progress.
proc(serve(O), open_if_closed(O) : go_to(kitchen) : pickup_coffee : go(O) : give_coffee(O)).

% The robot's life: the interrupts in priority order.  Each task is a
% search block: the monitor guards it while it is in progress.
proc(coffee_robot,
     prioritized_interrupts(
         [ interrupt(battery_low, search(go_to(dock) : charge)),
           interrupt(o, request(o), search(serve(o))),
           interrupt(true, wait)
         ])).

default_program(coffee_robot).
