/*  golem_conditions: holds/3, the truth of a condition in a situation.

    Footnote 2 of the paper: a condition is a formula with its situation
    argument suppressed, and phi[s] restores it.  Conditions use Reiter's
    connectives &, v, neg, =>, <=>, some(V, C) and all(V, C).  An atom is
    a fluent (primitive or defined, asked of the evaluator with the
    situation added) or a situation-independent predicate of the domain
    (such as the letter predicates m(B)), called as it stands.  Negation
    is Prolog's negation as failure, applied after pushing neg inwards
    as Reiter's Golog does, so the closed-world assumption of the paper's
    implementation (end of Section 3) holds here too; a negation that
    would flounder (unbound variables left in it) is an error, not a
    wrong answer.
*/
:- module(golem_conditions,
          [ holds/3,                  % +Condition, +S, +Ctx
            is_fluent/2               % +Domain, +Atom
          ]).

:- use_module(syntax).
:- use_module(context).
:- use_module(evaluator).
:- use_module(library(error)).
:- reexport(constructs, [substitute/4]).   % the paper's delta^v_x, here for conditions' users

%!  holds(+Condition, +S, +Ctx) is nondet.
%
%   Condition holds in S.  Free variables of Condition are bound to each
%   witness in turn, in the order the domain's clauses produce them.
holds(Cond, S, Ctx) :-
    must_be(nonvar, Cond),
    holds_condition(Cond, S, Ctx).

holds_condition(P & Q, S, Ctx) :-
    holds(P, S, Ctx),
    holds(Q, S, Ctx).
holds_condition(P v Q, S, Ctx) :-
    (   holds(P, S, Ctx)
    ;   holds(Q, S, Ctx)
    ).
holds_condition(P => Q, S, Ctx) :-
    holds(neg(P) v Q, S, Ctx).
holds_condition(P <=> Q, S, Ctx) :-
    holds((P => Q) & (Q => P), S, Ctx).
holds_condition(neg(P), S, Ctx) :-
    holds_negation(P, S, Ctx).
holds_condition(some(V, P), S, Ctx) :-
    substitute(V, _, P, P1),
    holds(P1, S, Ctx).
holds_condition(all(V, P), S, Ctx) :-
    holds(neg(some(V, neg(P))), S, Ctx).
holds_condition(Atom, S, Ctx) :-
    \+ connective(Atom),
    holds_atom(Atom, S, Ctx).

%!  holds_negation(+Condition, +S, +Ctx) is nondet.
%
%   neg(Condition) holds in S.  As in Reiter's Golog, negation is pushed
%   through the connectives (the Lloyd-Topor transformations) so that
%   negation as failure is applied only to atoms and to some(V, P), where
%   the variables it must not bind are already bound: all(x, item(x) =>
%   has(x)) becomes neg(some(x, item(x) & neg(has(x)))).
holds_negation(P & Q, S, Ctx) :-
    holds(neg(P) v neg(Q), S, Ctx).
holds_negation(P v Q, S, Ctx) :-
    holds(neg(P) & neg(Q), S, Ctx).
holds_negation(P => Q, S, Ctx) :-
    holds(P & neg(Q), S, Ctx).
holds_negation(P <=> Q, S, Ctx) :-
    holds(neg((P => Q) & (Q => P)), S, Ctx).
holds_negation(neg(P), S, Ctx) :-
    holds(P, S, Ctx).
holds_negation(all(V, P), S, Ctx) :-
    holds(some(V, neg(P)), S, Ctx).
holds_negation(some(V, P), S, Ctx) :-
    substitute(V, '$bound', P, Closed),
    not_floundering(Closed, neg(some(V, P))),
    \+ holds(some(V, P), S, Ctx).
holds_negation(Atom, S, Ctx) :-
    \+ connective(Atom),
    not_floundering(Atom, neg(Atom)),
    \+ holds_atom(Atom, S, Ctx).

%!  not_floundering(+Negated, +Condition) is det.
%
%   Negation as failure answers "is there no way at all?" when the negated
%   condition still has unbound variables, which is not what neg means
%   (it flounders).  golem refuses to answer then, naming the condition.
not_floundering(Negated, Condition) :-
    (   ground(Negated)
    ->  true
    ;   format(string(Message),
               "the condition ~q negates an atom with unbound variables, so negation as failure cannot answer it; bind them first (for example some(x, generator(x) & neg(...)))",
               [Condition]),
        throw(error(golem_error(floundering, Message), _))
    ).

%!  connective(?Condition) is nondet.
%
%   Condition is built by a connective rather than being an atom.
connective(_ & _).
connective(_ v _).
connective(_ => _).
connective(_ <=> _).
connective(neg(_)).
connective(some(_, _)).
connective(all(_, _)).

%!  holds_atom(+Atom, +S, +Ctx) is nondet.
holds_atom(Atom, S, Ctx) :-
    ctx_domain(Ctx, D),
    (   is_fluent(D, Atom)
    ->  fluent_holds(Atom, S, Ctx)
    ;   call(D:Atom)
    ).

%!  is_fluent(+Domain, +Atom) is semidet.
%
%   Atom has the name and arity of a declared fluent or defined fluent
%   of Domain (and so takes a situation argument).
is_fluent(D, Atom) :-
    functor(Atom, Name, Arity),
    functor(Pattern, Name, Arity),
    (   D:fluent(Pattern)
    ->  true
    ;   D:defined_fluent(Pattern)
    ).

