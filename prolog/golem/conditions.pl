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
            is_fluent/2,              % +Domain, +Atom
            floundering_negation/2    % +Condition, -Negation
          ]).

:- use_module(syntax).
:- use_module(context).
:- use_module(evaluator).
:- use_module(library(error)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(occurs), [sub_term/2]).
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

%!  floundering_negation(+Condition, -Negation) is semidet.
%
%   Some negation in Condition would be asked, as holds/3 asks it, while
%   a variable of one of Condition's own quantifiers is still unbound, so
%   that holds/3 would raise the floundering error: some(x,
%   neg(delivered(x))).  Seen from the condition alone, without running
%   it: an atom binds the quantified variables it names (a comparison
%   other than =, is, member/2, memberchk/2 and between/3 binds none), a
%   disjunction only those both branches bind.  Variables from outside
%   the condition (a pi's) are taken as bound.  Negation is the
%   quantified variable's name where it was written.
floundering_negation(Cond, Negation) :-
    catch(( positive(Cond, [], _), fail ), flounders(Negation), true).

%   positive(+C, +Unbound0, -Unbound): C asked as holds/3 does; Unbound
%   holds the quantified variables ('$unbound'(Name, _)) not yet bound.
positive(C, Free, Free) :- var(C), !.
positive(P & Q, Free0, Free) :- !,
    positive(P, Free0, Free1),
    positive(Q, Free1, Free).
positive(P v Q, Free0, Free) :- !,
    positive(P, Free0, Free1),
    positive(Q, Free0, Free2),
    union_by_identity(Free1, Free2, Free).
positive(P => Q, Free0, Free) :- !,
    positive(neg(P) v Q, Free0, Free).
positive(P <=> Q, Free0, Free) :- !,
    positive((P => Q) & (Q => P), Free0, Free).
positive(neg(P), Free0, Free) :- !,
    negative(P, Free0, Free).
positive(some(V, P), Free0, Free) :- !,
    Marker = '$unbound'(V, _),
    substitute(V, Marker, P, P1),
    positive(P1, [Marker|Free0], Free1),
    exclude(==(Marker), Free1, Free).
positive(all(V, P), Free0, Free) :- !,
    positive(neg(some(V, neg(P))), Free0, Free).
positive(Atom, Free0, Free) :-
    (   binding_atom(Atom)
    ->  exclude(occurs_in(Atom), Free0, Free)
    ;   Free = Free0
    ).

negative(C, Free, Free) :- var(C), !.
negative(P & Q, Free0, Free) :- !,
    positive(neg(P) v neg(Q), Free0, Free).
negative(P v Q, Free0, Free) :- !,
    positive(neg(P) & neg(Q), Free0, Free).
negative(P => Q, Free0, Free) :- !,
    positive(P & neg(Q), Free0, Free).
negative(P <=> Q, Free0, Free) :- !,
    positive(neg((P => Q) & (Q => P)), Free0, Free).
negative(neg(P), Free0, Free) :- !,
    positive(P, Free0, Free).
negative(all(V, P), Free0, Free) :- !,
    positive(some(V, neg(P)), Free0, Free).
negative(some(V, P), Free, Free) :- !,
    unbound_in(neg(some(V, P)), Free),
    positive(some(V, P), Free, _).
negative(Atom, Free, Free) :-
    unbound_in(neg(Atom), Free).

%   Negation names none of the unbound variables, or the check stops.
unbound_in(Negation, Free) :-
    (   member(Marker, Free),
        occurs_in(Negation, Marker)
    ->  named_markers(Negation, Named),
        throw(flounders(Named))
    ;   true
    ).

occurs_in(Term, Marker) :-
    sub_term(Sub, Term),
    Sub == Marker,
    !.

binding_atom(Atom) :-
    \+ ( compound(Atom),
          functor(Atom, Name, Arity),
          memberchk(Name/Arity, [\= /2, == /2, \== /2, < /2, > /2, =< /2, >= /2, =:= /2, =\= /2,
                                 @< /2, @> /2, @=< /2, @>= /2]) ).

union_by_identity(Xs, Ys, Zs) :-
    exclude(member_by_identity(Xs), Ys, New),
    append(Xs, New, Zs).

member_by_identity(Xs, Y) :-
    member(X, Xs),
    X == Y,
    !.

%   The term with each marker written as its variable's name again.
named_markers(T, T) :- var(T), !.
named_markers('$unbound'(V, _), V) :- !.
named_markers(T, T1) :-
    compound(T),
    !,
    T =.. [F|Args],
    maplist(named_markers, Args, Args1),
    T1 =.. [F|Args1].
named_markers(T, T).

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

