% Successor-state axioms whose frames the native store carries over in
% C++ (prolog/golem/frame_axioms.pl), in every form that analysis takes,
% and some it refuses, for the differential test of the native evaluator
% against regression (tests/test_native_evaluator.cpp) and the analysis's
% own test (tests/prolog/test_frame_axioms.pl).

thing(a).
thing(b).
thing(c).
colour(red).
colour(blue).

primitive_action(paint(X, C)) :- thing(X), colour(C).
primitive_action(swap(X, Y)) :- thing(X), thing(Y).
primitive_action(touch(X)) :- thing(X).
primitive_action(lift(N)) :- between(1, 3, N).
primitive_action(drop).
primitive_action(tag(X, T)) :- thing(X), member(T, [f(1), g(X)]).
primitive_action(toggle).

poss(paint(_, _), _).
poss(swap(X, Y), _) :- thing(X), thing(Y).
poss(touch(_), _).
poss(lift(_), _).
poss(drop, S) :- lifted(_, S).
poss(tag(_, _), _).
poss(toggle, _).

fluent(painted(_, _)).
fluent(touched(_)).
fluent(lifted(_)).
fluent(light).
fluent(tagged(_, _)).
fluent(paired(_)).
fluent(last_swap(_, _)).
fluent(seen(_)).
fluent(counted(_)).
fluent(lit(_)).
fluent(twin(_)).
fluent(same(_)).
fluent(marked(_)).
defined_fluent(busy).

% a constant in a guard (touching c takes every paint off), and a guard's
% variable used twice: a swap of a
% thing with itself takes every paint off
painted(a, red, s0).
painted(X, C, do(A, S)) :-
    A = paint(X, C)
    ;   painted(X, C, S), A \= paint(X, _), \+ A = swap(Z, Z), not(A = touch(c)).

% no guard at all, and effects that repeat atoms already there
touched(X, do(A, S)) :- A = touch(X) ; touched(X, S).

% integers, and an effect written as a clause of its own before the frame
lifted(N, do(lift(N), _)).
lifted(N, do(A, S)) :- lifted(N, S), A \= drop.

% no arguments
light(s0).
light(do(A, S)) :- A = toggle, \+ light(S) ; light(S), A \= toggle.

% compound arguments: tag(X, T) has a compound T, so the store runs the
% whole axiom for it; the frame copies compound atoms
tagged(X, T, do(A, S)) :- A = tag(X, T) ; tagged(X, T, S), A \= touch(X).

% compound atoms from effects, and a frame clause that is not the last
% clause for do(A, S): no frame
paired(p(X, Y), do(A, S)) :- paired(p(X, Y), S), A \= touch(X).
paired(p(X, Y), do(swap(X, Y), _)).

% a test that is not of A: no frame
last_swap(X, Y, do(A, S)) :- A = swap(X, Y) ; last_swap(X, Y, S), \+ A = swap(_, _), X \= Y.

% effects that test the action first, one way round or the other, then
% read the situation: they can have solutions for touch/1 and swap/2
% alone (the store runs them for no other action)
seen(C, do(A, S)) :- ( A = touch(X) ; swap(X, _) = A ), painted(X, C, S) ; seen(C, S), A \= toggle.

% effects that read something else before the action: they may have
% solutions for any action
counted(X, do(A, S)) :- thing(X), A = touch(X) ; counted(X, S), A \= drop.

% effects the store gives without Prolog (golem_frame_axioms:effect_rules/3):
% a fluent without arguments, as often as it holds; a join of two atoms
% through a variable, the second one ground; a variable twice in one atom
lit(X, do(A, S)) :- A = touch(X), light(S) ; lit(X, S), A \= drop.
twin(X, do(A, S)) :- A = swap(X, Y), painted(Y, C, S), painted(X, C, S) ; twin(X, S), A \= drop.
same(X, do(A, S)) :- A = touch(X), last_swap(Y, Y, S) ; same(X, S), A \= drop.

% effects that read a defined fluent: Prolog runs them
busy(S) :- lifted(_, S).
marked(X, do(A, S)) :- A = touch(X), busy(S) ; marked(X, S), A \= drop.

default_program(paint(b, blue) : swap(b, b) : touch(a) : lift(2) : toggle : tag(c, f(1)) : swap(a, c)).
