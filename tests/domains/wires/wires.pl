% Lamps in a list, not one fact each; axioms with do(A, S) in their
% heads and not/1; a fluent of one lamp (on) and one of two (wired).
% l3 to l7 are interchangeable, and in most worlds most of them are in no
% fact that names another lamp: the fast search's shortcuts for such
% members (docs/design.md, "Interchangeable objects") apply here as they
% do to the blocks world's clear blocks on the table.
:- discontiguous on/2, wired/3.
lamps([l1, l2, l3, l4, l5, l6, l7]).
lamp(L) :- lamps(Ls), member(L, Ls).

primitive_action(up(L)) :- lamp(L).
primitive_action(down(L)) :- lamp(L).
primitive_action(wire(L, M)) :- lamp(L), lamp(M), L \== M.
primitive_action(cut(L, M)) :- lamp(L), lamp(M), L \== M.
exogenous_action(down(L)) :- lamp(L).
exogenous_action(up(L)) :- lamp(L).
exogenous_action(cut(L, M)) :- lamp(L), lamp(M), L \== M.

poss(up(L), S) :- lamp(L), not(on(L, S)).
poss(down(L), S) :- on(L, S).
poss(wire(L, M), S) :- lamp(L), lamp(M), L \== M, not(wired(L, M, S)), not(wired(M, L, S)).
poss(cut(L, M), S) :- wired(L, M, S).

fluent(on(_)).
fluent(wired(_, _)).
on(l1, s0).
on(l2, s0).
wired(l1, l2, s0).
on(L, do(up(L), _)).
on(L, do(A, S)) :- on(L, S), not(A = down(L)).
wired(L, M, do(wire(L, M), _)).
wired(L, M, do(A, S)) :- wired(L, M, S), not(A = cut(L, M)).

defined_fluent(ready).
ready(S) :- on(l1, S), on(l2, S), wired(l1, l2, S), on(L, S), L \== l1, L \== l2.

default_program(pi(x, up(x)) : ?(ready) : pi(y, up(y) : ?(on(y))) : ?(ready)).
