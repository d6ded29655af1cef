% A small domain for testing each Trans and Final axiom: a counter that
% a raises and b lowers, and items that can be put down and dropped.

item(x1).
item(x2).
item(x3).

primitive_action(a).
primitive_action(b).
primitive_action(put(X)) :- item(X).

exogenous_action(drop(X)) :- item(X).
exogenous_action(a).

poss(a, _).
poss(b, S) :- count(N, S), N > 0.
poss(put(X), S) :- item(X), \+ has(X, S).
poss(drop(X), S) :- has(X, S).

fluent(count(_)).
fluent(has(_)).

count(0, s0).
count(N, do(A, S)) :-
    count(M, S),
    (   A = a
    ->  N is M + 1
    ;   A = b
    ->  N is M - 1
    ;   N = M
    ).

has(X, do(A, S)) :-
    A = put(X)
    ;   has(X, S), A \= drop(X).

defined_fluent(all_down).
all_down(S) :- \+ (item(X), \+ has(X, S)).

proc(put_two(X, Y), put(X) : put(Y)).
proc(raise_to(N), while(neg(count(N)), a)).
proc(either, (put(x1) | put(x2))).

default_program(raise_to(2)).
