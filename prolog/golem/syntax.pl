/*  golem_syntax: the operators of Golog programs and conditions.

    Reiter's Golog operators for conditions (docs/design.md, "The domain file"):
    & (and), v (or), => (implies), <=> (equivalent).  Sequence ':' and
    choice '|' keep their standard Prolog priorities.  A module that
    imports this one can read and write programs in the paper's syntax.
*/
:- module(golem_syntax,
          [ op(800, xfy, &),
            op(850, xfy, v),
            op(870, xfy, =>),
            op(880, xfy, <=>),
            golem_operator/3,
            declare_golem_operators/1
          ]).

%!  golem_operator(?Priority, ?Type, ?Name) is nondet.
%
%   The operators a domain module needs to read the paper's syntax.
golem_operator(800, xfy, &).
golem_operator(850, xfy, v).
golem_operator(870, xfy, =>).
golem_operator(880, xfy, <=>).

%!  declare_golem_operators(+Module) is det.
%
%   Makes the program operators local to Module, so that a domain file
%   loaded into Module, and program text read in Module, use them.
declare_golem_operators(Module) :-
    forall(golem_operator(P, T, N), op(P, T, Module:N)).
