/*  golem_symmetry: objects a domain cannot tell apart.

    Section 5.1's distractor blocks n and f carry no letters: nothing in
    the domain's axioms, its situation-independent facts or the program
    distinguishes one from the other, so two worlds that differ only by
    swapping them are the same world to the monitor (the same actions are
    possible, the same programs terminate).  A search over worlds
    (golem_search) can then look at one of the two only.

    Objects are the atoms in the domain's situation-independent facts
    (block(n), r(r1), ...).  Two objects are interchangeable when they
    occur in exactly the same facts up to their own name; an object named
    in any rule of the domain (poss/2, a successor-state axiom, a
    procedure, ...) or in the program is interchangeable with nothing.
    Fluent facts about s0 are the initial world, not part of the theory:
    searches start from a later world.
*/
:- module(golem_symmetry,
          [ static_classes/2,         % +Module, -Classes
            program_classes/3         % +Module, +Prog, -Classes
          ]).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(assoc)).
:- use_module(library(ordsets)).
:- use_module(declarations, [declaration/2]).

%!  static_classes(+Module, -Classes) is det.
%
%   Classes (lists of two or more atoms, in declaration order) of objects
%   that the domain's facts and rules cannot tell apart.
static_classes(Module, Classes) :-
    findall(Fact, static_fact(Module, Fact), Facts),
    findall(O, ( member(F, Facts), F =.. [_|Args], member(O, Args), atom(O) ), Os0),
    list_to_set(Os0, Objects),
    named_in_rules(Module, Named0),
    sort(Named0, Named),
    exclude(ord_member_of(Named), Objects, Candidates),
    profiles(Facts, Profiles),
    maplist(keyed_by_profile(Profiles), Candidates, Keyed),
    group_by_profile(Keyed, Groups),
    include(longer_than_one, Groups, Classes).

ord_member_of(Set, X) :- ord_memberchk(X, Set).

%!  program_classes(+Module, +Prog, -Classes) is det.
%
%   The static classes without the objects Prog names.
program_classes(Module, Prog, Classes) :-
    (   catch(Module:'$golem_static_classes'(Static), _, fail)
    ->  true
    ;   static_classes(Module, Static)
    ),
    term_atoms(Prog, InProg),
    maplist(exclude(member_of(InProg)), Static, Reduced),
    include(longer_than_one, Reduced, Classes).

member_of(List, X) :- memberchk(X, List).
longer_than_one([_, _|_]).

%   A situation-independent fact: a clause with body true of a predicate
%   that is not a fluent and not one of golem's declarations.
static_fact(Module, Head) :-
    current_predicate(Module:Name/Arity),
    Arity > 0,
    functor(Head, Name, Arity),
    \+ predicate_property(Module:Head, imported_from(_)),
    \+ declaration_or_fluent(Module, Name, Arity),
    \+ ( clause(Module:Head, Body), Body \== true ),
    clause(Module:Head, true).

declaration_or_fluent(_, Name, Arity) :-
    (   declaration(Name, Arity)
    ->  true
    ;   Name/Arity == '$golem_static_classes'/1
    ).
declaration_or_fluent(Module, Name, Arity) :-
    Arity > 0,                              % a fluent has its situation argument
    Arity0 is Arity - 1,
    functor(Pattern, Name, Arity0),
    (   catch(Module:fluent(Pattern), _, fail)
    ;   catch(Module:defined_fluent(Pattern), _, fail)
    ),
    !.

%   Atoms named by a rule (a clause with a body), a procedure, a default
%   program, or a fluent clause about a situation other than s0.
named_in_rules(Module, Named) :-
    findall(A, ( domain_clause(Module, Head, Body),
                 named_clause(Module, Head, Body),
                 term_atoms(Head-Body, As),
                 member(A, As) ),
            Named0),
    list_to_set(Named0, Named).

domain_clause(Module, Head, Body) :-
    current_predicate(Module:Name/Arity),
    functor(Head, Name, Arity),
    \+ predicate_property(Module:Head, imported_from(_)),
    clause(Module:Head, Body).

named_clause(_, Head, Body) :-
    Body \== true, !,
    Head \= '$golem_static_classes'(_).
named_clause(_, proc(_, _), _) :- !.
named_clause(_, default_program(_), _) :- !.
named_clause(Module, Head, true) :-
    functor(Head, Name, Arity),
    declaration_or_fluent(Module, Name, Arity),
    Arity > 0,
    arg(Arity, Head, Situation),
    Situation \== s0,
    \+ memberchk(Name/Arity, [fluent/1, defined_fluent/1, primitive_action/1, exogenous_action/1]).

%   Profiles is an assoc from each object to its profile: the facts it is
%   in, with the object blanked, sorted.  One pass over the facts, so that
%   a domain of many facts loads in time near linear in their number.
profiles(Facts, Profiles) :-
    findall(Object-Blanked,
            ( member(F, Facts), F =.. [P|Args], sort(Args, Distinct),
              member(Object, Distinct), atom(Object),
              maplist(blank(Object), Args, BArgs), Blanked =.. [P|BArgs] ),
            Pairs),
    keysort(Pairs, Sorted),
    group_pairs_by_key(Sorted, ByObject),
    maplist(sorted_value, ByObject, Sorted1),
    list_to_assoc(Sorted1, Profiles).

sorted_value(Key-Values, Key-Sorted) :-
    msort(Values, Sorted).

keyed_by_profile(Profiles, Object, Profile-Object) :-
    (   get_assoc(Object, Profiles, Profile) -> true ; Profile = [] ).

blank(Object, Arg, Blanked) :-
    (   Arg == Object
    ->  Blanked = '$self'
    ;   Blanked = Arg
    ).

% Groups objects of equal profile, classes and members in first-seen
% order: sorted by profile (stable, so members stay in order), then the
% groups by their first member's place.
group_by_profile(Keyed, Groups) :-
    numbered(Keyed, 0, Numbered),
    keysort(Numbered, ByProfile),
    group_pairs_by_key(ByProfile, Grouped),
    pairs_values(Grouped, Members),
    maplist(first_place, Members, Placed),
    keysort(Placed, InOrder),
    pairs_values(InOrder, Numbered1),
    maplist(pairs_values, Numbered1, Groups).

numbered([], _, []).
numbered([Profile-Object|Rest], I, [Profile-(I-Object)|Numbered]) :-
    I1 is I + 1,
    numbered(Rest, I1, Numbered).

first_place(Members, First-Members) :-
    Members = [First-_|_].

%!  term_atoms(+Term, -Atoms) is det.
term_atoms(Term, Atoms) :-
    findall(A, sub_atom_of(Term, A), Atoms0),
    list_to_set(Atoms0, Atoms).

sub_atom_of(T, A) :-
    (   atom(T)
    ->  A = T
    ;   compound(T)
    ->  T =.. [_|Args],
        member(Arg, Args),
        sub_atom_of(Arg, A)
    ).
