/*  golem_procedure_calls: procedures that call themselves before a step.

    Not in the paper.  Trans of a procedure call is Trans of its body
    (Section 2.1), so a procedure whose body can reach a call of itself
    before any action or test (proc(p, p), or ping and pong calling each
    other) makes Trans recurse without ever stepping.  Such a cycle of
    initial calls is found here from the procedure facts, through the
    construct table, and reported when the domain loads.  A cycle whose
    arguments change (a countdown through if) may still end, so a cycle is
    a warning; at run time the inference budget of each Trans step ends
    one that does not (golem_lookahead, bounded_trans/5).
*/
:- module(golem_procedure_calls,
          [ initial_call_cycle/3      % +Module, -Head, -Cycle
          ]).

:- use_module(constructs).
:- use_module(library(lists)).

%!  initial_call_cycle(+Module, -Head, -Cycle) is nondet.
%
%   The procedure fact proc(Head, _) of Module can call itself before any
%   action or test, through Cycle (a list of Name/Arity, from Head's and
%   back to it).  Once per procedure name.
initial_call_cycle(Module, Head, Cycle) :-
    catch(clause(Module:proc(Head, _), true), _, fail),
    callable(Head),
    functor(Head, Name, Arity),
    once(path_back(Module, Name/Arity, Name/Arity, [Name/Arity], Path)),
    reverse(Path, Cycle).

%   A path of initial calls from From back to Start.
path_back(Module, Start, From, Seen, [Start|Seen]) :-
    calls_initially(Module, From, Start).
path_back(Module, Start, From, Seen, Path) :-
    calls_initially(Module, From, Next),
    Next \== Start,
    \+ memberchk(Next, Seen),
    path_back(Module, Start, Next, [Next|Seen], Path).

calls_initially(Module, Name/Arity, Callee) :-
    functor(Head, Name, Arity),
    catch(clause(Module:proc(Head, Body), true), _, fail),
    initial_call(Body, Module, Call),
    functor(Call, CName, CArity),
    Callee = CName/CArity.

%   Call is a procedure call Body may make before any action or test.
initial_call(P, _, _) :-
    var(P),
    !,
    fail.
initial_call(P1 : P2, Module, Call) :- !,
    (   initial_call(P1, Module, Call)
    ;   nullable(P1),
        initial_call(P2, Module, Call)
    ).
initial_call(P, Module, Call) :-
    construct(P, Kinds),
    !,
    P =.. [_|Arguments],
    nth1(I, Kinds, program),
    nth1(I, Arguments, Sub),
    initial_call(Sub, Module, Call).
initial_call(P, Module, P) :-
    callable(P),
    catch(clause(Module:proc(P, _), true), _, fail),
    !.

%   Final without a step, whatever holds (procedure calls count as not:
%   a cycle through them is then not found, never found wrongly).
nullable(P) :- var(P), !, fail.
nullable(nil).
nullable(star(_)).
nullable(while(_, _)).
nullable(P1 : P2) :- nullable(P1), nullable(P2).
nullable(P1 | P2) :- ( nullable(P1) -> true ; nullable(P2) ).
nullable(if(_, P1, P2)) :- ( nullable(P1) -> true ; nullable(P2) ).
nullable(pi(_, P)) :- nullable(P).
nullable(conc(P1, P2)) :- nullable(P1), nullable(P2).
nullable(pconc(P1, P2)) :- nullable(P1), nullable(P2).
nullable(iconc(_)).
nullable(search(P)) :- nullable(P).
