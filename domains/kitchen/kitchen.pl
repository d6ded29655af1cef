% Two dishes cooked concurrently with one pan: ConGolog's conc (De
% Giacomo, Lesperance & Levesque, AIJ 2000) under the paper's execution
% monitor.
%
%   golem run domains/kitchen/kitchen.pl --exo domains/kitchen/kitchen.exo
%
% Each dish takes the pan, cooks in it and puts it back; the pan must be
% clean to cook in, and only one dish can hold it.  The program has no
% search block, so the monitor guards it whole, as in the paper: a
% spill that makes the pan dirty while a dish holds it makes the
% interleaving in progress impossible, and the shortest repair is to put
% the pan down, wash it and take it again.
%
% A plain domain file, in the style of Reiter's Knowledge in Action.
% Recovery tries actions in the order they are declared here.

dish(pasta).
dish(soup).

% ---------------------------------------------------------------------------
% Actions, in the order recovery enumerates them.

primitive_action(take_pan(D)) :- dish(D).
primitive_action(cook(D)) :- dish(D).
primitive_action(put_back_pan(D)) :- dish(D).
primitive_action(wash_pan).

exogenous_action(spill).

% ---------------------------------------------------------------------------
% Action precondition axioms.

poss(take_pan(D), S) :- dish(D), \+ pan_taken(S).
poss(cook(D), S) :- holds_pan(D, S), \+ pan_dirty(S), \+ cooked(D, S).
poss(put_back_pan(D), S) :- holds_pan(D, S).
poss(wash_pan, S) :- \+ pan_taken(S), pan_dirty(S).

poss(spill, S) :- \+ pan_dirty(S).

pan_taken(S) :- holds_pan(_, S).

% ---------------------------------------------------------------------------
% Fluents and their successor-state axioms.

fluent(holds_pan(_)).
fluent(cooked(_)).
fluent(pan_dirty).

holds_pan(D, do(A, S)) :-
    A = take_pan(D)
    ;   holds_pan(D, S), A \= put_back_pan(D).

cooked(D, do(A, S)) :-
    A = cook(D)
    ;   cooked(D, S).

pan_dirty(do(A, S)) :-
    A = spill
    ;   pan_dirty(S), A \= wash_pan.

defined_fluent(dinner_ready).
dinner_ready(S) :- cooked(pasta, S), cooked(soup, S).

% ---------------------------------------------------------------------------
% Procedures.

proc(prepare(D), take_pan(D) : cook(D) : put_back_pan(D)).

proc(dinner, conc(prepare(pasta), prepare(soup)) : ?(dinner_ready)).

default_program(dinner).
