/*  golem_explanation: why an exogenous program cannot have happened,
    and why a program has no step.

    The monitor performs an exogenous program with Do (Section 4.1).  When
    it has no execution in the current situation, the report it was built
    from contradicts the robot's model; the program is refused and the
    model kept.  This module says why, for the user: the first action of
    the program that is not possible where it would happen, and the first
    condition of its precondition axiom that fails there.

    Not in the paper: when a program has no Trans step at all, the same
    explanation is given for the first thing it would do (following the
    first part of sequences, the first branch of choices and concurrency,
    and the branch a condition selects): the action and the precondition
    atom that fails, or the test that does not hold.
*/
:- module(golem_explanation,
          [ impossibility/4,          % +Exo, +S, -Why, +Ctx
            blocked_step/4,           % +Prog, +S, -Why, +Ctx
            unchanging_block/3        % +Prog, +S, +Ctx
          ]).

:- use_module(context).
:- use_module(evaluator).
:- use_module(constructs, [straight_line/2, program_construct/1]).
:- use_module(conditions, [holds/3]).
:- use_module(library(lists)).
:- use_module(library(occurs), [sub_term/2]).
:- use_module(library(apply)).

%!  impossibility(+Exo, +S, -Why, +Ctx) is det.
%
%   Why (a string) explains why Exo has no execution from S.
impossibility(Exo, S, Why, Ctx) :-
    (   straight_line(Exo, Actions)
    ->  first_impossible(Actions, S, Why, Ctx)
    ;   format(string(Why), "the exogenous program ~q has no execution in the current situation", [Exo])
    ).

first_impossible([], _, "the exogenous program has no execution in the current situation", _).
first_impossible([A|As], S, Why, Ctx) :-
    (   once(possible(A, S, Ctx))
    ->  successor(A, S, S1, Ctx),
        first_impossible(As, S1, Why, Ctx)
    ;   failed_precondition(A, S, Ctx, Failed)
    ->  format(string(Why), "~q is not possible: ~w", [A, Failed])
    ;   format(string(Why), "~q is not possible: no precondition axiom (poss/2) allows it", [A])
    ).

%   The first condition of a matching poss/2 clause that fails in S,
%   its atoms written without their situation argument (a disjunction
%   too: "carrying(l2);robot_at(o1) fails").  A condition that takes the
%   situation apart otherwise than as its last argument (a pattern golem
%   rewrote when the domain loaded) is not shown: its text would show a
%   situation, which differs from run to run.
failed_precondition(A, S, Ctx, Failed) :-
    ctx_domain(Ctx, D),
    clause(D:poss(A, S), Body),
    first_failing(Body, S, D, Goal),
    !,
    (   shown_without_situation(Goal, S)
    ->  describe(Goal, S, D, Failed)
    ;   Failed = "a condition of its precondition axiom that reads the situation's history fails"
    ).

first_failing((G1, G2), S, D, Goal) :- !,
    (   \+ call(D:G1)
    ->  Goal = G1
    ;   once(call(D:G1)),
        first_failing(G2, S, D, Goal)
    ).
first_failing(G, _, D, G) :-
    \+ call(D:G).

shown_without_situation(Goal, S) :-
    goal_without_situation(Goal, S, Shown),
    \+ ( sub_term(T, Shown), nonvar(T), T = _:_ ),
    \+ ( sub_term(T, Shown), T == S ),
    \+ ( sub_term(T, Shown), nonvar(T), T = '$golem_sit'(_) ).

%   Goal with each atom whose last argument is S written without it,
%   through Prolog's control constructs.
goal_without_situation(G, _, G) :-
    var(G),
    !.
goal_without_situation(G, S, G1) :-
    control(G, Parts, G1, Parts1),
    !,
    maplist(part_without_situation(S), Parts, Parts1).
goal_without_situation(G, S, Atom) :-
    situation_free(G, S, _, Atom),
    !.
goal_without_situation(G, _, G).

part_without_situation(S, Part, Part1) :-
    goal_without_situation(Part, S, Part1).

control((A ; B), [A, B], (A1 ; B1), [A1, B1]).
control((A , B), [A, B], (A1 , B1), [A1, B1]).
control((A -> B), [A, B], (A1 -> B1), [A1, B1]).
control(\+ A, [A], \+ A1, [A1]).
control(not(A), [A], \+ A1, [A1]).

%   A fluent without its situation argument ("clear(o2) does not hold"),
%   a negated one ("ontable(r1) holds"), anything else as it stands.
describe(not(G), S, D, Text) :- !,
    describe(\+ G, S, D, Text).
describe(\+ G, S, D, Text) :- !,
    (   situation_free(G, S, D, Atom)
    ->  shown(Atom, "~W holds", Text)
    ;   shown(G, "~W holds", Text)
    ).
describe(G, S, D, Text) :-
    (   situation_free(G, S, D, Atom)
    ->  shown(Atom, "~W does not hold", Text)
    ;   goal_without_situation(G, S, Shown),
        shown(Shown, "~W fails", Text)
    ).

%!  shown(+Term, +Format, -Text) is det.
%
%   Text is Format with Term written quoted and its variables as _: the
%   names Prolog gives variables differ from run to run, and a message
%   (in the JSONL trace, say) must not.
shown(Term, Format, Text) :-
    copy_term(Term, Copy),
    term_variables(Copy, Vars),
    maplist(=('$VAR'('_')), Vars),
    format(string(Text), Format, [Copy, [quoted(true), numbervars(true)]]).

%   G without its situation argument S: a fluent's atom, or a defined
%   predicate's (locked_between(o3, o4) for locked_between(o3, o4, S)).
situation_free(G, S, _D, Atom) :-
    compound(G),
    G =.. [F|Args],
    append(Front, [Last], Args),
    Last == S,
    Atom =.. [F|Front].

%!  blocked_step(+Prog, +S, -Why, +Ctx) is semidet.
%
%   Why (a string) says what the first thing Prog would do in S is, and
%   why it cannot be done; fails when that cannot be told (a call of an
%   unknown form, a program variable).
blocked_step(Prog, S, Why, Ctx) :-
    ctx_domain(Ctx, D),
    first_thing(Prog, S, D, Ctx, Thing),
    thing_reason(Thing, S, Why, Ctx).

first_thing(P, _, _, _, _) :-
    var(P),
    !,
    fail.
first_thing(nil : P2, S, D, Ctx, Thing) :- !,
    first_thing(P2, S, D, Ctx, Thing).
first_thing(P1 : _, S, D, Ctx, Thing) :- !,
    first_thing(P1, S, D, Ctx, Thing).
first_thing(?(C), _, _, _, test(C)) :- !.
first_thing((P1 | _), S, D, Ctx, Thing) :- !,
    first_thing(P1, S, D, Ctx, Thing).
first_thing(conc(P1, _), S, D, Ctx, Thing) :- !,
    first_thing(P1, S, D, Ctx, Thing).
first_thing(pconc(P1, _), S, D, Ctx, Thing) :- !,
    first_thing(P1, S, D, Ctx, Thing).
first_thing(search(P), S, D, Ctx, Thing) :- !,
    first_thing(P, S, D, Ctx, Thing).
first_thing(pi(_, P), S, D, Ctx, Thing) :- !,
    first_thing(P, S, D, Ctx, Thing).
first_thing(if(C, P1, P2), S, D, Ctx, Thing) :- !,
    (   once(holds(C, S, Ctx))
    ->  first_thing(P1, S, D, Ctx, Thing)
    ;   first_thing(P2, S, D, Ctx, Thing)
    ).
first_thing(while(C, P), S, D, Ctx, Thing) :- !,
    once(holds(C, S, Ctx)),
    first_thing(P, S, D, Ctx, Thing).
first_thing(P, _, _, _, _) :-
    program_construct(P),
    !,
    fail.
first_thing(Call, S, D, Ctx, Thing) :-
    catch(D:proc(Call, Body), _, fail),
    !,
    first_thing(Body, S, D, Ctx, Thing).
first_thing(A, _, _, _, action(A)).

%!  unchanging_block(+Prog, +S, +Ctx) is semidet.
%
%   The first thing Prog would do in S is an action whose failing
%   precondition condition no single action of the robot changes: after
%   each primitive action, done from S, the condition is as true or as
%   false as it is in S.  A cheap sign, for the user, that no plan
%   repairs it (an action might still change it from elsewhere).
unchanging_block(Prog, S, Ctx) :-
    ctx_domain(Ctx, D),
    first_thing(Prog, S, D, Ctx, action(A)),
    ground(A),
    \+ once(possible(A, S, Ctx)),
    clause(D:poss(A, S), Body),
    first_failing(Body, S, D, Goal),
    !,
    sub_term(T, Goal), T == S,                  % the condition reads the situation
    !,
    \+ ( D:primitive_action(B),
          ground(B),
          successor(B, S, S1, Ctx),
          situation_replaced(Goal, S, S1, Goal1),
          \+ same_truth(D, Goal, Goal1) ).

same_truth(D, G1, G2) :-
    (   \+ call(D:G1)
    ->  \+ call(D:G2)
    ;   \+ \+ call(D:G2)
    ).

%   T with each occurrence of the situation S (compared with ==) as S1.
situation_replaced(T, S, S1, T1) :-
    (   T == S
    ->  T1 = S1
    ;   compound(T)
    ->  T =.. [F|Args],
        maplist(situation_in(S, S1), Args, Args1),
        T1 =.. [F|Args1]
    ;   T1 = T
    ).

situation_in(S, S1, T, T1) :-
    situation_replaced(T, S, S1, T1).

thing_reason(test(C), _, Why, _) :-
    shown(C, "the test ?(~W) does not hold", Why).
thing_reason(action(A), S, Why, Ctx) :-
    (   ground(A)
    ->  first_impossible([A], S, Why, Ctx)
    ;   shown(A, "no instance of ~W is possible", Why)
    ).
