% Procedures written as Prolog rules, whose bodies depend on their
% arguments (Reiter's Knowledge in Action defines procedures with
% parameters; a rule is one way to spell that in Prolog): tidy(N) is a
% search block when N > 0.  Asked with its arguments unbound, the rule
% raises an instantiation error, so golem must not run it that way.

item(x1).
item(x2).

primitive_action(put(X)) :- item(X).
primitive_action(wait).

exogenous_action(drop(X)) :- item(X).

poss(put(X), S) :- item(X), \+ has(X, S).
poss(wait, _).
poss(drop(X), S) :- has(X, S).

fluent(has(_)).

has(X, do(put(X), _)).
has(X, do(A, S)) :- has(X, S), A \= drop(X).

proc(tidy(N), Body) :-
    (   N > 0
    ->  Body = search(put(x1) : ?(has(x1)))
    ;   Body = wait
    ).
proc(both, conc(tidy(1), wait)).

default_program(both).
