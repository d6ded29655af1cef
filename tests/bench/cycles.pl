% The benchmark domain: the paper's blocks world, and a round of work for
% a robot that builds "rome" and then puts every block back on the table.
:- discontiguous proc/2.
:- include('../../domains/blocks/blocks.pl').

% Puts every block that is not on the table onto it, top first.
proc(unbuild,
     while(some(x, block(x) & neg(ontable(x))),
           pi(x, ?(clear(x) & neg(ontable(x))) : moveToTable(x)))).

proc(round, makeRome : ?(goal) : unbuild).
