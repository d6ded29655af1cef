% A domain whose procedure builds, at run time, an action whose argument
% is nested 20,000 deep: deeper than SWI-Prolog's writer can recurse on
% an 8 MiB C stack.  Traces must write it, abbreviated, without a crash.
primitive_action(carry(_)).
poss(carry(_), _).

fluent(carried(_)).
carried(X, do(A, S)) :- A = carry(X) ; carried(X, S).

proc(deep, carry(Load)) :- chain(20000, Load).

chain(0, box).
chain(N, wrapped(Inner)) :- N > 0, M is N - 1, chain(M, Inner).

default_program(deep).
