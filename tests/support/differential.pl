/*  golem_differential: the native evaluator against the regression one.

    For seeded random histories of a domain (actions possible where they
    are done, drawn from the robot's and the world's actions, with some
    fictitious sensed/2 actions mixed in), compares at the end of each
    history, between the two evaluators:
      - every primitive fluent asked with all arguments unbound, as the
        ordered list of its solutions;
      - the same with the first, and with the last, argument bound to
        each constant of the domain;
      - every ground atom over the domain's constants (up to a cap);
      - every ground atom of each defined fluent over the constants;
      - poss/2 for every ground action of the domain.
    Reports the first difference found.  In order atoms_first, the
    ground atoms come first, in random order, after every fluent of the
    situation before the last action was computed natively: the native
    store then answers each by running its axioms for that atom alone
    (cpp/src/native/store.cpp, ground_holds), not from its fluent's atoms.
*/
:- module(golem_differential, [differential_check/6]).

:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).

%!  differential_check(+Domain, +FirstSeed, +Count, +MaxLength, +Order, -Report) is det.
%
%   Order is lists_first or atoms_first; Report is ok(Queries) or
%   mismatch(Seed, History, What).
differential_check(Domain, First, Count, MaxLength, Order, Report) :-
    golem_context:golem_context([domain(Domain), evaluator(regression)], R),
    golem_context:golem_context([domain(Domain), evaluator(native)], N),
    domain_actions(Domain, Actions),
    domain_constants(Domain, Actions, Constants),
    Last is First + Count - 1,
    check_seeds(First, Last, MaxLength, Order, Domain, Actions, Constants, R, N, 0, Report).

check_seeds(Seed, Last, _, _, _, _, _, _, _, Queries, ok(Queries)) :-
    Seed > Last, !.
check_seeds(Seed, Last, MaxLength, Order, D, Actions, Constants, R, N, Q0, Report) :-
    set_random(seed(Seed)),
    random_between(0, MaxLength, Length),
    golem_evaluator:initial_situation(SR0, R),
    golem_evaluator:initial_situation(SN0, N),
    random_history(Length, D, Actions, R, SR0, SR, N, SN0, SN0, SN, SNBefore, [], History),
    compare_atoms_first(Order, D, Constants, R, SR, N, SN, SNBefore, Q0, Q1, What),
    compare_situations(D, Actions, Constants, R, SR, N, SN, Q1, Q2, What),
    (   var(What)
    ->  Next is Seed + 1,
        check_seeds(Next, Last, MaxLength, Order, D, Actions, Constants, R, N, Q2, Report)
    ;   Report = mismatch(Seed, History, What)
    ).

%   A random history: possible actions (in the regression situation, and
%   checked possible natively too), or now and then a sensed/2 flip.
%   SNBefore is the native situation before the last action (SN0's when
%   there is none).
random_history(0, _, _, _, SR, SR, _, SN, Before, SN, Before, H0, H) :- !,
    reverse(H0, H).
random_history(K, D, Actions, R, SR0, SR, N, SN0, Before0, SN, Before, H0, H) :-
    include(possible_in(R, SR0), Actions, Possible),
    (   Possible == []
    ->  reverse(H0, H), SR = SR0, SN = SN0, Before = Before0
    ;   (   maybe(0.1), random_flip(D, R, SR0, Flip)
        ->  A = Flip
        ;   random_member(A, Possible)
        ),
        golem_evaluator:successor(A, SR0, SR1, R),
        golem_evaluator:successor(A, SN0, SN1, N),
        K1 is K - 1,
        random_history(K1, D, Actions, R, SR1, SR, N, SN1, SN0, SN, Before, [A|H0], H)
    ).

%   In order atoms_first: every fluent of SNBefore computed, then the
%   ground atoms of the primitive fluents at SN, shuffled, compared.
compare_atoms_first(lists_first, _, _, _, _, _, _, _, Q, Q, _).
compare_atoms_first(atoms_first, D, Constants, R, SR, N, SN, SNBefore, Q0, Q, What) :-
    findall(P, D:fluent(P), Fluents),
    forall(member(P, Fluents), findall(P, golem_evaluator:fluent_holds(P, SNBefore, N), _)),
    findall(A, ( member(P, Fluents), ground_atoms(P, Constants, As), member(A, As) ), Atoms),
    random_permutation(Atoms, Shuffled),
    foldl(compare_truth(R, SR, N, SN, What), Shuffled, Q0, Q).

possible_in(Ctx, S, A) :-
    once(golem_evaluator:possible(A, S, Ctx)).

%   A flip sets a true atom false, or makes true an atom that was true
%   initially (so that it is well-typed for the domain).
random_flip(D, R, S, sensed(Atom, Value)) :-
    findall(P, D:fluent(P), Fluents),
    random_member(P, Fluents),
    (   maybe(0.5)
    ->  findall(P, golem_evaluator:fluent_holds(P, S, R), True),
        True \== [],
        random_member(Atom, True),
        Value = false
    ;   findall(P, call(D:P, s0), Initial),
        Initial \== [],
        random_member(Atom, Initial),
        Value = true
    ).

%   Every ground action the domain declares (robot's, then world's).
domain_actions(D, Actions) :-
    findall(A, ( D:primitive_action(A), ground(A) ), Robot),
    findall(A, ( catch(D:exogenous_action(A), _, fail), ground(A) ), World),
    append(Robot, World, All),
    list_to_set(All, Actions).

%   The atomic arguments of the domain's actions and of its initial atoms.
domain_constants(D, Actions, Constants) :-
    findall(C, ( member(A, Actions), A =.. [_|Args], member(C, Args), atomic(C) ), C1),
    findall(C, ( D:fluent(P), call(D:P, s0), P =.. [_|Args], member(C, Args), atomic(C) ), C2),
    append(C1, C2, Cs),
    list_to_set(Cs, Constants).

%   What is left unbound when the evaluators agree, and bound to the
%   first difference otherwise.
compare_situations(D, Actions, Constants, R, SR, N, SN, Q0, Q, What) :-
    findall(P, D:fluent(P), Fluents),
    foldl(compare_fluent(Constants, R, SR, N, SN, What), Fluents, Q0, Q1),
    findall(A, ( D:defined_fluent(F), ground_atoms(F, Constants, As), member(A, As) ), Defined),
    foldl(compare_truth(R, SR, N, SN, What), Defined, Q1, Q2),
    foldl(compare_poss(R, SR, N, SN, What), Actions, Q2, Q).

compare_fluent(Constants, R, SR, N, SN, What, Pattern, Q0, Q) :-
    (   nonvar(What)
    ->  Q = Q0
    ;   copy_term(Pattern, P),
        compare_solutions(P, R, SR, N, SN, What),
        functor(P, _, Arity),
        bound_queries(P, Arity, Constants, Bound),
        foldl(compare_bound(R, SR, N, SN, What), Bound, 0, QB),
        ground_atoms(P, Constants, Atoms),
        foldl(compare_truth(R, SR, N, SN, What), Atoms, 0, QG),
        Q is Q0 + 1 + QB + QG
    ).

compare_bound(R, SR, N, SN, What, P, Q0, Q) :-
    (   var(What)
    ->  compare_solutions(P, R, SR, N, SN, What)
    ;   true
    ),
    Q is Q0 + 1.

compare_solutions(P, R, SR, N, SN, What) :-
    findall(P, golem_evaluator:fluent_holds(P, SR, R), ByRegression),
    findall(P, golem_evaluator:fluent_holds(P, SN, N), ByNative),
    (   ByRegression == ByNative
    ->  true
    ;   What = solutions(P, regression(ByRegression), native(ByNative))
    ).

%   The fluent with its first, or last, argument bound to each constant.
bound_queries(P, Arity, Constants, Queries) :-
    (   Arity >= 2
    ->  findall(Q, ( member(C, Constants), copy_term(P, Q), arg(1, Q, C) ), First),
        findall(Q, ( member(C, Constants), copy_term(P, Q), arg(Arity, Q, C) ), LastArg),
        append(First, LastArg, Queries)
    ;   Queries = []
    ).

%   Ground atoms of the fluent over the constants (at most 400).
ground_atoms(P, Constants, Atoms) :-
    findall(A, ( copy_term(P, A), term_variables(A, Vs), maplist(constant(Constants), Vs) ), All),
    length(All, Len),
    Take is min(Len, 400),
    length(Atoms, Take),
    append(Atoms, _, All).

constant(Constants, V) :-
    member(V, Constants).

compare_truth(R, SR, N, SN, What, Atom, Q0, Q) :-
    (   var(What)
    ->  truth(golem_evaluator:fluent_holds(Atom, SR, R), T1),
        truth(golem_evaluator:fluent_holds(Atom, SN, N), T2),
        (   T1 == T2
        ->  true
        ;   What = truth(Atom, regression(T1), native(T2))
        )
    ;   true
    ),
    Q is Q0 + 1.

compare_poss(R, SR, N, SN, What, A, Q0, Q) :-
    (   var(What)
    ->  truth(golem_evaluator:possible(A, SR, R), T1),
        truth(golem_evaluator:possible(A, SN, N), T2),
        (   T1 == T2
        ->  true
        ;   What = poss(A, regression(T1), native(T2))
        )
    ;   true
    ),
    Q is Q0 + 1.

truth(Goal, T) :-
    (   call(Goal)
    ->  T = true
    ;   T = false
    ).
