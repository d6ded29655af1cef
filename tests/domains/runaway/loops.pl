% Runaways a domain can hold: a defined fluent whose rules call each other
% without end, procedures that call themselves before any step, and
% objects without end for pi.  Each run must end at a budget.
primitive_action(tick).
poss(tick, _).

fluent(ticked).
ticked(do(A, S)) :- A = tick ; ticked(S).

defined_fluent(ready).
ready(S) :- set(S).
set(S) :- ready(S).

proc(p, p).
proc(ping, pong).
proc(pong, ping).

natural(N) :- between(1, inf, N).

default_program(tick).
