/*  The floundering check seen without running (golem_conditions'
    floundering_negation/2) against holds/3 running: on 3,000 random
    conditions over the toy domain, a condition the check passes never
    raises the floundering error in any of a few situations; every one
    that does raise it is found; and the check finds the conditions the
    issue names.

        swipl --on-error=status -g run_tests -t halt tests/prolog/test_floundering.pl
*/
:- use_module(library(plunit)).
:- use_module(library(random)).
:- use_module('../../prolog/golem/domain').
:- use_module('../../prolog/golem/context').
:- use_module('../../prolog/golem/conditions').
:- use_module('../../prolog/golem/syntax').

:- prolog_load_context(directory, Dir),
   directory_file_path(Dir, '../domains/toy.pl', Path),
   load_domain(Path, unit_flounder_toy, _).

ctx(Ctx) :- golem_context([domain(unit_flounder_toy)], Ctx).

situations([s0, do(put(x1), s0), do(put(x2), do(a, s0)), do(put(x3), do(put(x1), do(a, s0)))]).

%   A random condition of depth at most Depth over the quantified names
%   in scope (Names) and the toy domain's atoms.
random_condition(0, Names, C) :- !,
    random_atom(Names, C).
random_condition(Depth, Names, C) :-
    D1 is Depth - 1,
    random_between(0, 8, K),
    (   K =< 1 -> random_atom(Names, C)
    ;   K == 2 -> random_condition(D1, Names, P), random_condition(D1, Names, Q), C = (P & Q)
    ;   K == 3 -> random_condition(D1, Names, P), random_condition(D1, Names, Q), C = (P v Q)
    ;   K == 4 -> random_condition(D1, Names, P), C = neg(P)
    ;   K == 5 -> random_condition(D1, Names, P), random_condition(D1, Names, Q), C = (P => Q)
    ;   K == 6 -> fresh_name(Names, V), random_condition(D1, [V|Names], P), C = some(V, P)
    ;   K == 7 -> fresh_name(Names, V), random_condition(D1, [V|Names], P), C = all(V, P)
    ;   random_condition(D1, Names, P), random_condition(D1, Names, Q), C = (P <=> Q)
    ).

fresh_name(Names, V) :-
    length(Names, N),
    atom_concat(v, N, V).

random_atom(Names, Atom) :-
    random_term(Names, T),
    random_between(0, 4, K),
    (   K == 0 -> Atom = item(T)
    ;   K == 1 -> Atom = has(T)
    ;   K == 2 -> random_member(N, [0, 1, 2]), Atom = count(N)
    ;   K == 3 -> Atom = all_down
    ;   random_term(Names, U), Atom = (T \= U)
    ).

random_term(Names, T) :-
    (   Names \== [], maybe(0.7)
    ->  random_member(T, Names)
    ;   random_member(T, [x1, x2, x3])
    ).

raises_floundering(C, Ctx) :-
    situations(Ss),
    member(S, Ss),
    catch(( forall(holds(C, S, Ctx), true), fail ),
          error(golem_error(floundering, _), _),
          true),
    !.

:- begin_tests(floundering_seen_without_running).

test(the_issue_s_condition_is_found) :-
    floundering_negation(some(x, neg(has(x))), Negation),
    Negation == neg(has(x)).
test(a_generator_first_binds_it) :-
    \+ floundering_negation(some(x, item(x) & neg(has(x))), _),
    \+ floundering_negation(all(x, item(x) => has(x)), _).
test(a_negated_quantifier_is_closed) :-
    \+ floundering_negation(neg(some(x, has(x))), _),
    \+ floundering_negation(all(x, neg(has(x))), _).
test(a_disjunction_binds_only_what_both_branches_bind) :-
    floundering_negation(some(x, (item(x) v all_down) & neg(has(x))), _).
test(a_comparison_binds_nothing) :-
    floundering_negation(some(x, x \= x1 & neg(has(x))), _).
test(what_the_check_passes_never_flounders_when_run, [true(Wrong == [])]) :-
    ctx(Ctx),
    set_random(seed(20261217)),
    findall(C, ( between(1, 3000, _),
                 random_condition(3, [], C),
                 \+ floundering_negation(C, _),
                 raises_floundering(C, Ctx) ),
            Wrong).
%   Over the toy domain, whose atoms bind what they name, the check also
%   finds every condition that floundered when run (about 500 of the 3,000).
test(and_it_finds_those_that_do, [true(Missed-Floundered == []-true)]) :-
    ctx(Ctx),
    set_random(seed(42)),
    findall(C, ( between(1, 3000, _), random_condition(3, [], C), raises_floundering(C, Ctx) ), Run),
    length(Run, N),
    ( N > 300 -> Floundered = true ; Floundered = N ),
    exclude([C]>>floundering_negation(C, _), Run, Missed).

:- end_tests(floundering_seen_without_running).
