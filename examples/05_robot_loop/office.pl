% Example 5's domain: a mail robot in a small office, whose actions can
% fail.  The hall opens onto o3 and o4, and o3 onto o4.  A door the
% world locks cannot be passed; go(R) goes through an unlocked door from
% where the robot is.  (tests/test_action_handlers.cpp uses it too.)

room(hall).  room(o3).  room(o4).

door(hall, o3).
door(hall, o4).
door(o3, o4).

connects(A, B) :- door(A, B).
connects(A, B) :- door(B, A).

primitive_action(go(R)) :- room(R).
primitive_action(give_mail(R)) :- room(R).

exogenous_action(lock(A, B)) :- door(A, B).

poss(go(R), S) :- room(R), at(Q, S), connects(Q, R), \+ locked_between(Q, R, S).
poss(give_mail(R), S) :- at(R, S), \+ has_mail(R, S).
poss(lock(A, B), S) :- door(A, B), \+ locked(A, B, S).

locked_between(Q, R, S) :- ( locked(Q, R, S) ; locked(R, Q, S) ).

fluent(at(_)).
fluent(locked(_, _)).
fluent(has_mail(_)).

at(hall, s0).
at(R, do(A, S)) :-
    A = go(R)
    ;   at(R, S), A \= go(_).

locked(A, B, do(E, S)) :-
    E = lock(A, B)
    ;   locked(A, B, S).

has_mail(R, do(A, S)) :-
    A = give_mail(R)
    ;   has_mail(R, S).

proc(deliver(R), go(R) : give_mail(R)).

% The example's round: o4's mail, then o3's.
proc(round, deliver(o4) : deliver(o3)).

default_program(deliver(o4)).
