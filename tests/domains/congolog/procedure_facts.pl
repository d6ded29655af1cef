% procedure_rules.pl with its procedures as facts, one for each argument
% the programs of the tests call them with: the same domain in another
% spelling, which must run the same.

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

proc(tidy(1), search(put(x1) : ?(has(x1)))).
proc(tidy(0), wait).
proc(both, conc(tidy(1), wait)).

default_program(both).
