/*  golem_native: the native fluent evaluator (progression).

    The same meaning as golem_regression (Section 2's successor-state
    axioms, run as the domain wrote them), computed differently: a
    situation is a node of a tree held in C++ (cpp/src/native/store.cpp),
    written '$golem_sit'(Node), and the true atoms of each primitive
    fluent at a node are computed once, when first asked for, by running
    the domain's axioms for do(A, Parent) with the parent's fluents
    answered from the store.  A fluent query is then a lookup, whatever
    the length of the history.  The atoms are kept in the order the
    axioms give them, so enumeration (and so pi and recovery) chooses as
    regression does.  A situation asked a few ground atoms before any of
    its fluents' atoms are known (as the worlds a recovery search tests
    are) answers each by running the axioms for that atom alone, as
    regression would from its parent's atoms (store.cpp, ground_holds).

    Every primitive fluent F of a domain gets, when the domain loads, the
    clause F(X1, ..., Xn, '$golem_sit'(N)) :- golem_native_holds(N, F(X1,
    ..., Xn)), so that the domain's own clauses (poss/2, defined
    fluents, successor-state axioms) read native situations too.
*/
:- module(golem_native,
          [ native_clause/3           % +Name, +Arity, -Clause
          ]).

:- use_module(context).
:- use_module(library(apply)).
:- use_module(library(lists)).

initial_situation('$golem_sit'(Root), Ctx) :-
    ctx_domain(Ctx, D),
    golem_native_root(D, Root).

successor(A, '$golem_sit'(Node), '$golem_sit'(Child), _) :-
    golem_native_child(Node, A, Child).

fluent_holds(F, S, Ctx) :-
    ctx_domain(Ctx, D),
    call(D:F, S).

last_action('$golem_sit'(Node1), '$golem_sit'(Node), A, _) :-
    golem_native_parent(Node1, Parent, A),
    Parent == Node.

situation_actions('$golem_sit'(Node), Actions, _) :-
    golem_native_history(Node, Actions).

situation_recent('$golem_sit'(Node), Limit, Recent, Length, _) :-
    golem_native_recent(Node, Limit, Recent, Length).

situation_term('$golem_sit'(Node), Term, _) :-
    golem_native_history(Node, Actions),
    foldl(do_action, Actions, s0, Term).

do_action(A, S, do(A, S)).

%!  native_clause(+Name, +Arity, -Clause) is det.
%
%   The clause by which fluent Name/Arity (situation last) answers for
%   native situations.
native_clause(Name, Arity, (Head :- golem_native:golem_native_holds(Node, Atom))) :-
    N is Arity - 1,
    length(Args, N),
    Atom =.. [Name|Args],
    append(Args, ['$golem_sit'(Node)], HeadArgs),
    Head =.. [Name|HeadArgs].
