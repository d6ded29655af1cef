% 14 switches, each toggled on its own; the world can reset them all.
% After a reset, the shortest recovery toggles every switch back on: a
% breadth-first search over 2^14 worlds (no two switches are
% interchangeable, since the program names each), long enough for a run
% to show its progress on a terminal (tests/test_progress.cpp).

switch(s1).
switch(s2).
switch(s3).
switch(s4).
switch(s5).
switch(s6).
switch(s7).
switch(s8).
switch(s9).
switch(s10).
switch(s11).
switch(s12).
switch(s13).
switch(s14).

primitive_action(toggle(X)) :- switch(X).
primitive_action(wait).
exogenous_action(reset).

poss(toggle(X), _) :- switch(X).
poss(wait, _).
poss(reset, _).

fluent(on(_)).
on(X, s0) :- switch(X).
on(X, do(A, S)) :- A = toggle(X), \+ on(X, S) ; on(X, S), \+ A = toggle(X), \+ A = reset.

default_program(wait : ?(on(s1) & on(s2) & on(s3) & on(s4) & on(s5) & on(s6) & on(s7) & on(s8) & on(s9) & on(s10) & on(s11) & on(s12) & on(s13) & on(s14))).
