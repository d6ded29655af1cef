% Three branches of six steps each, for the lookahead over ConGolog's
% interleavings (golem-bench, section 6).  Branch B's step I needs its
% step I - 1 done.  The last step of a branch, finish(B), needs a free
% slot, and there are only two: conc of all three branches cannot
% finish, while any two can.

branch(a).  branch(b).  branch(c).

primitive_action(step(B, I)) :- branch(B), between(1, 5, I).
primitive_action(finish(B)) :- branch(B).

poss(step(B, I), S) :- branch(B), between(1, 5, I), ( I =:= 1 -> true ; I0 is I - 1, done(B, I0, S) ).
poss(finish(B), S) :- branch(B), done(B, 5, S), \+ finished(B, S), slots_taken(N, S), N < 2.

fluent(done(_, _)).
fluent(finished(_)).

done(B, I, do(A, S)) :-
    A = step(B, I)
    ;   done(B, I, S).

finished(B, do(A, S)) :-
    A = finish(B)
    ;   finished(B, S).

slots_taken(N, S) :- findall(B, finished(B, S), Bs), length(Bs, N).

proc(branch_steps(B), step(B, 1) : step(B, 2) : step(B, 3) : step(B, 4) : step(B, 5) : finish(B)).

default_program(conc(branch_steps(a), branch_steps(b))).
