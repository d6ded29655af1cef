/*  golem_symmetry: objects a domain cannot tell apart.

    Section 5.1's distractor blocks n and f carry no letters: nothing in
    the domain's axioms, its situation-independent predicates or the
    program distinguishes one from the other, so two worlds that differ
    only by swapping them are the same world to the monitor (the same
    actions are possible, the same programs terminate).  A search over
    worlds (golem_search) can then look at one of the two only.

    What decides it is what the theory answers, not how its clauses are
    spelled (issue 13): block(n) as a fact, or block(B) :- blocks(L),
    member(B, L); r(r1) as a fact, or r(B) computed from B's name.

    - A static predicate is a predicate of the domain, not a fluent or
      one of golem's declarations, whose clauses call only static
      predicates and side-effect-free built-ins (which may read names).
      It is visible when a clause of the rest of the theory (axioms,
      declarations, procedures) mentions it; the others serve static
      predicates only (blocks/1 above).  The extension of a visible one
      is all it answers, asked with its arguments unbound; so are those
      of primitive_action/1, exogenous_action/1, fluent/1 and
      defined_fluent/1, which take no situation either.
    - Objects are the atoms in those extensions.  Two objects are
      interchangeable when they occur in exactly the same answers up to
      their own name (at any depth): swapping them maps every extension
      onto itself.  An atom the rest of the theory or the program names
      is interchangeable with nothing.  Fluent facts about s0 are the
      initial world, not part of the theory: searches start from a later
      world.
    - The rest of the theory must not read names: its clauses call only
      domain predicates, golem's own and built-ins that give the same
      answers for renamed atoms (=, is, member/2, ...), not name or
      order ones (atom_chars/2, @</2, msort/2, ...), and programs do
      not compare objects by standard order.  If a clause does, or a
      visible extension cannot be computed (an error, unbounded), no
      objects are interchangeable.  Missing a symmetry costs search
      time; claiming a false one would make a search skip the world its
      plan goes through.
*/
:- module(golem_symmetry,
          [ static_classes/2,         % +Module, -Classes
            theory_classes/3,         % +Module, -Classes, -Internal
            program_classes/3         % +Module, +Prog, -Classes
          ]).

:- use_module(library(lists)).
:- use_module(library(occurs), [sub_term/2]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(assoc)).
:- use_module(library(ordsets)).
:- use_module(declarations, [declaration/2]).
:- use_module(clause_goals, [body_goal/2]).
:- use_module(ground_memo).

%!  static_classes(+Module, -Classes) is det.
%
%   Classes (lists of two or more atoms, in first-seen order) of objects
%   that the domain's theory cannot tell apart.
static_classes(Module, Classes) :-
    theory_classes(Module, Classes, _).

%!  program_classes(+Module, +Prog, -Classes) is det.
%
%   The static classes without the objects Prog names; none if Prog
%   compares by standard order or asks a static predicate that only
%   static predicates use (its extension was not looked at).
program_classes(Module, Prog, Classes) :-
    (   catch(Module:'$golem_symmetry'(Static, Internal), _, fail)
    ->  true
    ;   theory_classes(Module, Static, Internal)
    ),
    % each recovery asks it; kept for a ground program (golem_ground_memo)
    memo_answer(program_classes, classes(Static, Internal, Prog), Classes,
                classes_not_named(Static, Internal, Prog, Classes)).

classes_not_named(Static, Internal, Prog, Classes) :-
    (   (   order_comparison_in(Prog)
        ;   member(Name/Arity, Internal), mentions(Prog, Name/Arity)
        )
    ->  Classes = []
    ;   term_atoms(Prog, InProg),
        maplist(exclude(member_of(InProg)), Static, Reduced),
        include(longer_than_one, Reduced, Classes)
    ).

member_of(List, X) :- memberchk(X, List).
longer_than_one([_, _|_]).

%!  theory_classes(+Module, -Classes, -Internal) is det.
%
%   Classes as static_classes/2; Internal the static predicates (Name/Arity)
%   whose extensions were not computed, as no other part of the theory
%   mentions them.
theory_classes(Module, Classes, Internal) :-
    domain_predicates(Module, Predicates),
    static_predicates(Module, Predicates, Static),
    subtract(Predicates, Static, Rest),
    partition(extension_declaration, Rest, Declared, Theory),
    exclude(mentioned_by(Module, Theory), Static, Internal),
    subtract(Static, Internal, Visible),
    append(Visible, Declared, Extended),
    append(Static, Declared, Answering),
    (   \+ reads_names(Module, Theory),
        forall(member(D, Declared), calls_only(Module, Answering, D)),
        maplist(extension(Module), Extended, Extensions0)
    ->  distinct_extensions(Extensions0, [], Extensions),
        append(Extensions, Answers),
        named_atoms(Module, Theory, Named0),
        findall(Name, member(Name/_, Predicates), PredicateNames),
        append(PredicateNames, Named0, Named1),     % defined_fluent(goal): goal is no object
        sort(Named1, Named),
        answer_classes(Answers, Named, Classes)
    ;   Classes = []
    ).

%   An extension whose answers have the arguments of an earlier one's is
%   left out (exogenous_action(A) :- primitive_action(A), in most
%   domains): a swap maps the one onto itself exactly when it maps the
%   other, and the two add alike to every object's profile.  Seen holds
%   the sorted argument lists of the extensions kept.
distinct_extensions([], _, []).
distinct_extensions([Extension|Extensions], Seen, Distinct) :-
    maplist(answer_arguments, Extension, Arguments0),
    msort(Arguments0, Arguments),
    (   memberchk(Arguments, Seen)
    ->  Distinct = Distinct1
    ;   Distinct = [Extension|Distinct1]
    ),
    distinct_extensions(Extensions, [Arguments|Seen], Distinct1).

answer_arguments(Answer, Arguments) :-
    (   compound(Answer)
    ->  compound_name_arguments(Answer, _, Arguments)
    ;   Arguments = []
    ).

%   The declarations that take no situation and describe the world's
%   vocabulary: their extensions are compared like those of static
%   predicates.
extension_declaration(primitive_action/1).
extension_declaration(exogenous_action/1).
extension_declaration(fluent/1).
extension_declaration(defined_fluent/1).

%!  domain_predicates(+Module, -Predicates) is det.
%
%   The predicates (Name/Arity) the domain file defines, golem's own
%   ('$golem_...') left out.
domain_predicates(Module, Predicates) :-
    findall(Name/Arity,
            ( current_predicate(Module:Name/Arity),
              \+ sub_atom(Name, 0, _, _, '$'),
              functor(Head, Name, Arity),
              \+ predicate_property(Module:Head, imported_from(_))
            ),
            Predicates).

%!  static_predicates(+Module, +Predicates, -Static) is det.
%
%   The static ones among Predicates: the largest set of non-fluent,
%   non-declaration predicates whose clauses call only each other and
%   side-effect-free built-ins.
static_predicates(Module, Predicates, Static) :-
    exclude(situational(Module), Predicates, Candidates),
    static_fixpoint(Module, Candidates, Static).

situational(_, Name/Arity) :-
    declaration(Name, Arity), !.
situational(Module, Name/Arity) :-
    fluent_predicate(Module, Name, Arity).

static_fixpoint(Module, Candidates, Static) :-
    partition(calls_only(Module, Candidates), Candidates, Kept, Dropped),
    (   Dropped == []
    ->  Static = Kept
    ;   static_fixpoint(Module, Kept, Static)
    ).

calls_only(Module, Candidates, Name/Arity) :-
    functor(Head, Name, Arity),
    forall(( clause(Module:Head, Body), body_goal(Body, Goal) ),
           static_goal(Module, Candidates, Goal)).

static_goal(_, _, Goal) :-
    builtin_use(Goal, _), !.
static_goal(_, Candidates, Goal) :-
    Goal \= _:_,
    functor(Goal, Name, Arity),
    memberchk(Name/Arity, Candidates).

%   A fluent: the predicate of a declared fluent or defined fluent, whose
%   last argument is the situation.
fluent_predicate(Module, Name, Arity) :-
    Arity > 0,
    Arity0 is Arity - 1,
    functor(Pattern, Name, Arity0),
    (   catch(Module:fluent(Pattern), _, fail)
    ;   catch(Module:defined_fluent(Pattern), _, fail)
    ),
    !.

%!  builtin_use(+Goal, -Use) is semidet.
%
%   Goal is a side-effect-free built-in; Use is renamed when it answers
%   the same for atoms renamed consistently (equality, arithmetic, lists),
%   names when it reads their names or their standard order.
builtin_use(Goal, Use) :-
    Goal \= _:_,
    functor(Goal, Name, Arity),
    builtin(Name, Arity, Use, _).

%   builtin(Name, Arity, Use, Modes): Modes marks with + the arguments
%   that must be ground for the built-in to answer as the relation it
%   stands for (X == a does not, with X unbound: it fails, yet a == a
%   holds).
builtin(true, 0, renamed, []).
builtin(false, 0, renamed, []).
builtin(fail, 0, renamed, []).
builtin((=), 2, renamed, [?, ?]).
builtin((\=), 2, renamed, [+, +]).
builtin((==), 2, renamed, [+, +]).
builtin((\==), 2, renamed, [+, +]).
builtin(is, 2, renamed, [?, +]).
builtin((<), 2, renamed, [+, +]).
builtin((>), 2, renamed, [+, +]).
builtin((=<), 2, renamed, [+, +]).
builtin((>=), 2, renamed, [+, +]).
builtin((=:=), 2, renamed, [+, +]).
builtin((=\=), 2, renamed, [+, +]).
builtin(member, 2, renamed, [?, +]).
builtin(memberchk, 2, renamed, [+, +]).
builtin(between, 3, renamed, [+, +, ?]).
builtin(succ, 2, renamed, [+, ?]).
builtin(plus, 3, renamed, [+, +, ?]).
builtin(length, 2, renamed, [+, ?]).
builtin(append, 3, renamed, [+, +, ?]).
builtin(nth0, 3, renamed, [?, +, ?]).
builtin(nth1, 3, renamed, [?, +, ?]).
builtin(last, 2, renamed, [+, ?]).
builtin(reverse, 2, renamed, [+, ?]).
builtin(select, 3, renamed, [?, +, ?]).
builtin(subtract, 3, renamed, [+, +, ?]).
builtin(sum_list, 2, renamed, [+, ?]).
builtin(numlist, 3, renamed, [+, +, ?]).
builtin(atom, 1, renamed, [+]).
builtin(number, 1, renamed, [+]).
builtin(integer, 1, renamed, [+]).
builtin(var, 1, renamed, [+]).
builtin(nonvar, 1, renamed, [+]).
builtin(ground, 1, renamed, [+]).
builtin(is_list, 1, renamed, [+]).
builtin(compound, 1, renamed, [+]).
builtin(callable, 1, renamed, [+]).
builtin((@<), 2, names, [+, +]).
builtin((@>), 2, names, [+, +]).
builtin((@=<), 2, names, [+, +]).
builtin((@>=), 2, names, [+, +]).
builtin(compare, 3, names, [?, +, +]).
builtin(msort, 2, names, [+, ?]).
builtin(sort, 2, names, [+, ?]).
builtin(sort, 4, names, [+, +, +, ?]).
builtin(list_to_set, 2, names, [+, ?]).
builtin(max_list, 2, names, [+, ?]).
builtin(min_list, 2, names, [+, ?]).
builtin(atom_chars, 2, names, [+, ?]).
builtin(atom_codes, 2, names, [+, ?]).
builtin(atom_length, 2, names, [+, ?]).
builtin(atom_concat, 3, names, [+, +, ?]).
builtin(atom_string, 2, names, [+, ?]).
builtin(atom_number, 2, names, [+, ?]).
builtin(sub_atom, 5, names, [+, ?, ?, ?, ?]).
builtin(char_code, 2, names, [+, ?]).
builtin(upcase_atom, 2, names, [+, ?]).
builtin(downcase_atom, 2, names, [+, ?]).

%!  reads_names(+Module, +Theory) is semidet.
%
%   A clause of Theory (the predicates that are neither static nor
%   compared by extension) reads names: it calls a built-in that answers
%   differently for renamed atoms, one that is not known to be free of
%   side effects, or another module (golem's own excepted); or a
%   procedure or the default program compares by standard order.
reads_names(Module, Theory) :-
    member(Name/Arity, Theory),
    functor(Head, Name, Arity),
    clause(Module:Head, Body),
    (   body_goal(Body, Goal),
        \+ name_blind_goal(Module, Goal)
    ;   memberchk(Name/Arity, [proc/2, default_program/1]),
        order_comparison_in(Head)
    ;   sub_term(Aggregate, Body),
        compound(Aggregate),
        Aggregate = aggregate_all(Spec, _, _),
        \+ ( nonvar(Spec), memberchk(Spec, [count, sum(_), bag(_)]) )
    ),
    !.

name_blind_goal(_, Goal) :-
    builtin_use(Goal, renamed), !.
name_blind_goal(_, Module:_) :-
    atom(Module),
    sub_atom(Module, 0, _, _, golem_), !.
name_blind_goal(Module, Goal) :-
    Goal \= _:_,
    \+ builtin_use(Goal, _),
    predicate_property(Module:Goal, implementation_module(Module)).

%   Standard order compares names: a condition ?(X @< Y) tells objects
%   apart by them.
order_comparison_in(Term) :-
    sub_term(Sub, Term),
    compound(Sub),
    functor(Sub, Name, 2),
    builtin(Name, 2, names, _),
    !.

%   Some clause of Theory mentions Name/Arity: a goal of a body, or a term
%   of that name and arity anywhere (a condition inside a procedure).
mentioned_by(Module, Theory, Name/Arity) :-
    member(TName/TArity, Theory),
    functor(Head, TName, TArity),
    clause(Module:Head, Body),
    mentions(Head-Body, Name/Arity),
    !.

mentions(Term, Name/Arity) :-
    sub_term(Sub, Term),
    compound(Sub),
    functor(Sub, Name, Arity),
    !.

%!  extension(+Module, +Indicator, -Answers) is semidet.
%
%   Answers are all that Indicator's predicate answers with its arguments
%   unbound (variables left in them numbered), as answer/2 asks it.
%   Fails if answer/2 cannot vouch for them, if the question raises an
%   error, or if it takes more than 200,000 inferences.
extension(Module, Name/Arity, Answers) :-
    functor(Head, Name, Arity),
    catch(call_with_inference_limit(findall(Head, answer(Module, Head), Answers0), 200000, Outcome), _, fail),
    Outcome \== inference_limit_exceeded,
    maplist(numbered_copy, Answers0, Answers).

%!  answer(+Module, +Goal) is nondet.
%
%   Goal, a call of static predicates and built-ins, run as Prolog runs
%   it, but refusing (the exception not_a_relation) where a built-in
%   would see an unbound argument its mode needs, or a negation or a
%   condition unbound variables: there Prolog's answers are not the
%   relation's (foo(X) :- X == a answers nothing for X unbound, yet
%   foo(a) holds).  Where nothing is refused, the answers to a question
%   with free arguments are every instance that holds.
answer(_, Goal) :-
    var(Goal), !,
    throw(not_a_relation).
answer(Module, (A, B)) :- !,
    answer(Module, A),
    answer(Module, B).
answer(Module, (If -> Then ; Else)) :- !,
    bound_or_refuse(If),
    (   answer(Module, If) -> answer(Module, Then) ; answer(Module, Else) ).
answer(Module, (If *-> Then ; Else)) :- !,
    bound_or_refuse(If),
    (   answer(Module, If) *-> answer(Module, Then) ; answer(Module, Else) ).
answer(Module, (A ; B)) :- !,
    (   answer(Module, A) ; answer(Module, B) ).
answer(Module, (If -> Then)) :- !,
    bound_or_refuse(If),
    (   answer(Module, If) -> answer(Module, Then) ).
answer(Module, (If *-> Then)) :- !,
    bound_or_refuse(If),
    (   answer(Module, If) *-> answer(Module, Then) ).
answer(Module, \+ G) :- !,
    bound_or_refuse(G),
    \+ answer(Module, G).
answer(Module, not(G)) :- !,
    answer(Module, \+ G).
answer(Module, once(G)) :- !,
    bound_or_refuse(G),
    once(answer(Module, G)).
answer(Module, ignore(G)) :- !,
    bound_or_refuse(G),
    ignore(answer(Module, G)).
answer(Module, forall(C, A)) :- !,
    answer(Module, \+ (C, \+ A)).
answer(Module, findall(T, G, L)) :- !,
    collected_or_refuse(T, G),
    findall(T, answer(Module, G), L).
answer(Module, findall(T, G, L, Tail)) :- !,
    collected_or_refuse(T, G),
    findall(T, answer(Module, G), L, Tail).
answer(Module, aggregate_all(count, G, N)) :- !,
    bound_or_refuse(G),
    aggregate_all(count, answer(Module, G), N).
answer(_, Goal) :-
    Goal \= _:_,
    functor(Goal, Name, Arity),
    builtin(Name, Arity, _, Modes), !,
    Goal =.. [_|Args],
    maplist(in_mode, Modes, Args),
    call(Goal).
answer(Module, Goal) :-
    Goal \= _:_,
    predicate_property(Module:Goal, implementation_module(Module)),
    !,
    clause(Module:Goal, Body),
    answer(Module, Body).
answer(_, _) :-
    throw(not_a_relation).

in_mode(?, _).
in_mode(+, Arg) :- bound_or_refuse(Arg).

bound_or_refuse(Term) :-
    (   ground(Term) -> true ; throw(not_a_relation) ).

%   findall(T, G, L) collects a relation's answers only when G has no
%   variables but T's (an unbound one outside would be quantified away).
collected_or_refuse(Template, Goal) :-
    term_variables(Template, Collected),
    term_variables(Goal, InGoal),
    (   forall(member(V, InGoal), ( member(C, Collected), C == V ))
    ->  true
    ;   throw(not_a_relation)
    ).

numbered_copy(Answer, Copy) :-
    copy_term(Answer, Copy),
    numbervars(Copy, 0, _).

%   The atoms named by the clauses of Theory, but for fluent facts about
%   s0 (the initial world).
named_atoms(Module, Theory, Named) :-
    findall(A,
            ( member(Name/Arity, Theory),
              functor(Head, Name, Arity),
              clause(Module:Head, Body),
              \+ initial_fact(Module, Head, Body),
              term_atoms(Head-Body, As),
              member(A, As) ),
            Named0),
    sort(Named0, Named).

initial_fact(Module, Head, true) :-
    functor(Head, Name, Arity),
    fluent_predicate(Module, Name, Arity),
    arg(Arity, Head, Situation),
    Situation == s0.

%!  answer_classes(+Answers, +Named, -Classes) is det.
%
%   The classes of objects (atoms of Answers, Named ones left out) that
%   can be swapped: exchanging two objects of a class everywhere maps the
%   set of Answers onto itself.  Such swaps compose, so every permutation
%   within classes does too.  Objects are first grouped by their profile
%   (the answers they are in, themselves blanked, the other candidates
%   made alike), which a swap keeps; then each group is split by trying
%   the swaps.
answer_classes(Answers, Named, Classes) :-
    sort(Answers, Set),
    foldl(atoms_in, Answers, Os0, []),
    list_to_set(Os0, Objects),
    exclude(ord_member_of(Named), Objects, Candidates),
    sort(Candidates, CandidateSet),
    answers_by_object(Set, ByObject),
    maplist(keyed_by_profile(ByObject, CandidateSet), Candidates, Keyed),
    group_by_profile(Keyed, Groups),
    foldl(swap_classes(ByObject), Groups, Classes0, []),
    include(longer_than_one, Classes0, Classes).

ord_member_of(Set, X) :- ord_memberchk(X, Set).

%   ByObject is an assoc from each atom to the answers it occurs in.  One
%   pass over the answers, so that a domain of many facts loads in time
%   near linear in their number.
answers_by_object(Set, ByObject) :-
    foldl(object_pairs, Set, Pairs, []),
    keysort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Grouped),
    list_to_assoc(Grouped, ByObject).

%   The pairs Object-Answer for the distinct atoms of Answer, as a
%   difference list.
object_pairs(Answer, Pairs0, Pairs) :-
    atoms_in(Answer, Atoms0, []),
    sort(Atoms0, Atoms),
    foldl(object_pair(Answer), Atoms, Pairs0, Pairs).

object_pair(Answer, Object, [Object-Answer|Pairs], Pairs).

%   atoms_in(+Term, -Atoms, ?Tail): the atoms that occur in Term as
%   arguments (or Term itself), left to right, as a difference list.
atoms_in(T, Atoms0, Atoms) :-
    (   atom(T)
    ->  Atoms0 = [T|Atoms]
    ;   compound(T)
    ->  compound_name_arity(T, _, Arity),
        atoms_in_args(1, Arity, T, Atoms0, Atoms)
    ;   Atoms0 = Atoms
    ).

atoms_in_args(I, Arity, T, Atoms0, Atoms) :-
    (   I > Arity
    ->  Atoms0 = Atoms
    ;   arg(I, T, Arg),
        atoms_in(Arg, Atoms0, Atoms1),
        I1 is I + 1,
        atoms_in_args(I1, Arity, T, Atoms1, Atoms)
    ).

object_answers(ByObject, Object, Answers) :-
    (   get_assoc(Object, ByObject, Answers) -> true ; Answers = [] ).

keyed_by_profile(ByObject, Candidates, Object, Profile-Object) :-
    object_answers(ByObject, Object, Answers),
    maplist(alike(Object, Candidates), Answers, Alike),
    msort(Alike, Profile).

%   Term with Object made '$self' and every other candidate '$other'.
alike(Object, Candidates, Term, Alike) :-
    (   Term == Object
    ->  Alike = '$self'
    ;   atom(Term), ord_memberchk(Term, Candidates)
    ->  Alike = '$other'
    ;   compound(Term)
    ->  compound_name_arguments(Term, F, Args),
        alike_list(Args, Object, Candidates, AArgs),
        compound_name_arguments(Alike, F, AArgs)
    ;   Alike = Term
    ).

alike_list([], _, _, []).
alike_list([T|Ts], Object, Candidates, [A|As]) :-
    alike(Object, Candidates, T, A),
    alike_list(Ts, Object, Candidates, As).

%   Splits a group of equal profile into classes of objects any two of
%   which can be swapped (the first of a class stands for it: swaps are
%   an equivalence).
swap_classes(ByObject, Group, Classes0, Classes) :-
    split_group(Group, ByObject, Classes0, Classes).

split_group([], _, Classes, Classes).
split_group([Object|Objects], ByObject, [[Object|Same]|Classes0], Classes) :-
    partition(swappable(ByObject, Object), Objects, Same, Others),
    split_group(Others, ByObject, Classes0, Classes).

%   The answers with A or B in them are the only ones a swap changes:
%   as a set, the swap must give them back.
swappable(ByObject, A, B) :-
    object_answers(ByObject, A, WithA),
    object_answers(ByObject, B, WithB),
    ord_union(WithA, WithB, Changed),
    maplist(swapped(A, B), Changed, Swapped0),
    sort(Swapped0, Swapped),
    Swapped == Changed.

swapped(A, B, Term, Swapped) :-
    (   Term == A
    ->  Swapped = B
    ;   Term == B
    ->  Swapped = A
    ;   compound(Term)
    ->  compound_name_arguments(Term, F, Args),
        swapped_list(Args, A, B, SArgs),
        compound_name_arguments(Swapped, F, SArgs)
    ;   Swapped = Term
    ).

swapped_list([], _, _, []).
swapped_list([T|Ts], A, B, [S|Ss]) :-
    swapped(A, B, T, S),
    swapped_list(Ts, A, B, Ss).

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
%
%   Atoms are the atoms that occur in Term as arguments (or Term itself),
%   sorted, each once.
term_atoms(Term, Atoms) :-
    atoms_in(Term, Atoms0, []),
    sort(Atoms0, Atoms).
