% Predicates that read a situation's structure, as Golog domains in the
% style of Reiter's Knowledge in Action do: a do(A, S) pattern in the
% head of a defined fluent, nested patterns, s0 in a head, a body
% unification S = do(A, _), and a helper giving the last action that a
% precondition uses.  Two objects u, w and a lamp; not/1 where the book
% writes it.

:- discontiguous defined_fluent/1.

obj(u). obj(w).

primitive_action(move(X, Y)) :- obj(X), obj(Y), X \= Y.
primitive_action(toggle).
exogenous_action(toggle).
exogenous_action(move(X, Y)) :- obj(X), obj(Y), X \= Y.

% The same move twice in a row is not allowed.
poss(move(X, Y), S) :- not(last_action(S, move(X, Y))).
poss(toggle, _).

fluent(moved(_)).
fluent(lit).
moved(X, do(A, S)) :- A = move(X, _) ; moved(X, S), not(A = move(_, X)).
lit(do(A, S)) :- A = toggle, not(lit(S)) ; lit(S), A \= toggle.

last_action(do(A, _), A).

defined_fluent(bad).
bad(do(move(u, w), _)).

defined_fluent(started).
started(s0) :- fail.
started(S) :- S = do(_, _).

defined_fluent(toggled_twice).
toggled_twice(do(toggle, do(toggle, _))).

defined_fluent(fresh).
fresh(s0).

defined_fluent(last_moved(_)).
last_moved(X, S) :- S = do(move(X, _), _).

proc(bad_move, move(u, w) : ?(bad)).
proc(twice, toggle : toggle : ?(toggled_twice)).
proc(tour, move(u, w) : pi(x, ?(last_moved(x)) : move(w, x)) : ?(started & neg(fresh))).

default_program(tour).
