% Example 4's domain: a robot that brings coffee from the kitchen to the
% offices that ordered one.  A plain domain file in the paper's style.

office(ann).
office(bob).
office(cy).

place(kitchen).
place(O) :- office(O).

% The robot's actions, in the order recovery tries them.
primitive_action(pick_up).
primitive_action(go(P)) :- place(P).
primitive_action(serve(O)) :- office(O).

% What the world may do: spill the coffee, or order more.
exogenous_action(spill).
exogenous_action(order(O)) :- office(O).

poss(pick_up, S) :- at(kitchen, S), \+ holding(S).
poss(go(P), S) :- place(P), at(Q, S), P \= Q.
poss(serve(O), S) :- at(O, S), holding(S).
poss(spill, S) :- holding(S).
poss(order(O), S) :- office(O), \+ ordered(O, S).

fluent(at(_)).
fluent(holding).
fluent(ordered(_)).
fluent(served(_)).

at(kitchen, s0).
at(P, do(A, S)) :- A = go(P) ; at(P, S), A \= go(_).

holding(do(A, S)) :- A = pick_up ; holding(S), A \= serve(_), A \= spill.

ordered(ann, s0).
ordered(cy, s0).
ordered(O, do(A, S)) :- A = order(O) ; ordered(O, S).

served(O, do(A, S)) :- A = serve(O) ; served(O, S).

% Done when everyone who ordered has been served.
defined_fluent(done).
done(S) :- \+ (ordered(O, S), \+ served(O, S)).

proc(deliver(O), if(at(kitchen), nil, go(kitchen)) : pick_up : go(O) : serve(O)).
proc(deliver_all,
     while(some(o, ordered(o) & neg(served(o))),
           pi(o, ?(ordered(o) & neg(served(o))) : deliver(o)))).

default_program(deliver_all : ?(done)).
