% The blocks world of Section 5.1 (domains/blocks/blocks.pl), its objects
% spelled differently: the blocks in one list, and the letter on a block
% computed from its name (r1 carries "r").  The same theory: every
% static predicate answers as in blocks.pl, so golem must find the same
% interchangeable blocks (n and f, r1 and r2, ...) and search as few
% worlds (issue 13).  The axioms and procedures below are blocks.pl's.

% ---------------------------------------------------------------------------
% Objects and the letters on them (situation independent).

blocks([r1, r2, o1, o2, o3, m1, m2, e1, a1, i1, i2, s1, n, f]).

block(B) :- blocks(Bs), member(B, Bs).

% The distractors n and f carry no letter.
letter(B, L) :- block(B), \+ memberchk(B, [n, f]), atom_chars(B, [L|_]).

r(B) :- letter(B, r).
o(B) :- letter(B, o).
m(B) :- letter(B, m).
e(B) :- letter(B, e).
a(B) :- letter(B, a).
i(B) :- letter(B, i).
s(B) :- letter(B, s).

% There is no block with the letter "p" (footnote 9).
:- dynamic p/1.

% ---------------------------------------------------------------------------
% Actions, in the order recovery enumerates them.

primitive_action(moveToTable(X)) :- block(X).
primitive_action(move(X, Y)) :- block(X), block(Y).

% Any action that is possible may also be done by the malicious agent.
exogenous_action(A) :- primitive_action(A).

% ---------------------------------------------------------------------------
% Action precondition axioms.

poss(move(X, Y), S) :- clear(X, S), clear(Y, S), X \= Y.
poss(moveToTable(X), S) :- clear(X, S), \+ ontable(X, S).

% ---------------------------------------------------------------------------
% Fluents and their successor-state axioms.

fluent(on(_, _)).
fluent(ontable(_)).
fluent(clear(_)).

% How golem report draws a world: as towers, X on Y for each on(X, Y),
% on the table for each ontable(X), as the paper's figures do.
drawing(towers(on, ontable)).

% Initially every block is on the table and clear, and nothing is on
% anything: on/3 has no clause for s0.

on(X, Y, do(A, S)) :-
    A = move(X, Y)
    ;   on(X, Y, S), A \= moveToTable(X), A \= move(X, _).

ontable(X, s0) :- block(X).
ontable(X, do(A, S)) :-
    A = moveToTable(X)
    ;   ontable(X, S), A \= move(X, _).

clear(X, s0) :- block(X).
clear(X, do(A, S)) :-
    (A = move(Y, _) ; A = moveToTable(Y)), on(Y, X, S)
    ;   clear(X, S), A \= move(_, X).

% ---------------------------------------------------------------------------
% The goal: SpellsRome v SpellsParis, defined over the fluents above.

defined_fluent(goal).
defined_fluent(spellsRome).
defined_fluent(spellsParis).

goal(S) :- spellsRome(S) ; spellsParis(S).

spellsRome(S) :-
    r(B3), o(B2), m(B1), e(B0),
    ontable(B0, S), on(B1, B0, S), on(B2, B1, S), on(B3, B2, S),
    clear(B3, S).

spellsParis(S) :-
    p(B4), a(B3), r(B2), i(B1), s(B0),
    ontable(B0, S), on(B1, B0, S), on(B2, B1, S), on(B3, B2, S),
    on(B4, B3, S), clear(B4, S).

% ---------------------------------------------------------------------------
% How to undo an action (footnote 8): undo(A, S, Undo) when Undo takes the
% world from do(A, S) back to S.  Optional; golem's undo-first recovery
% uses it.

undo(move(X, _), S, [moveToTable(X)]) :- ontable(X, S).
undo(move(X, _), S, [move(X, Z)]) :- on(X, Z, S).
undo(moveToTable(X), S, [move(X, Z)]) :- on(X, Z, S).

% ---------------------------------------------------------------------------
% The procedures of Example 2.1.

proc(tower, (makeParis | makeRome)).

proc(makeRome,
     pi(b0, ?(e(b0) & ontable(b0) & clear(b0)) :
     pi(b1, ?(m(b1)) : move(b1, b0) :
     pi(b2, ?(o(b2)) : move(b2, b1) :
     pi(b3, ?(r(b3)) : move(b3, b2)))))).

proc(makeParis,
     pi(b0, ?(s(b0) & ontable(b0) & clear(b0)) :
     pi(b1, ?(i(b1)) : move(b1, b0) :
     pi(b2, ?(r(b2)) : move(b2, b1) :
     pi(b3, ?(a(b3)) : move(b3, b2) :
     pi(b4, ?(p(b4)) : move(b4, b3))))))).

% The monitored program of Section 4.2: the procedure with its goal
% postfixed, as in the paper's query onlineEM((tower : ?(goal)), s0, S).
default_program(tower : ?(goal)).
