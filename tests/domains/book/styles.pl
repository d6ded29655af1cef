% Situation patterns in yet another style: objects in a list, poss/2 with
% s0 and do(A, _) heads, a body test S = s0, and a helper that walks the
% whole history recursively (pushes/2).

objects([p, q, r]).
obj(X) :- objects(L), member(X, L).
primitive_action(push(X)) :- obj(X).
primitive_action(rest).
exogenous_action(push(X)) :- obj(X).
% a push may not repeat the previous action
poss(push(X), s0) :- obj(X).
poss(push(X), do(A, _)) :- obj(X), A \= push(X).
poss(rest, S) :- not(S = s0).
fluent(pushed(_)).
pushed(X, do(A, S)) :- A = push(X) ; pushed(X, S).
defined_fluent(count_pushes(_)).
count_pushes(N, S) :- pushes(S, N).
pushes(S, 0) :- S = s0.
pushes(do(A, S), N) :- pushes(S, M), ( A = push(_) -> N is M + 1 ; N = M ).
default_program(push(p) : rest : push(p) : pi(x, ?(obj(x) & neg(pushed(x))) : push(x)) : ?(count_pushes(3))).
