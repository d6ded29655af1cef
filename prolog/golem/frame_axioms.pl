/*  golem_frame_axioms: the frame part of a successor-state axiom.

    Section 2's successor-state axioms, in Reiter's form
        F(x, do(a, s)) == gamma_F+(x, a, s) v F(x, s) & -gamma_F-(x, a, s),
    are mostly written as one clause whose last disjunct is the frame:
        on(X, Y, do(A, S)) :-
            A = move(X, Y)
        ;   on(X, Y, S), A \= moveToTable(X), A \= move(X, _).
    Run at do(A, S) with X and Y unbound, the frame gives the atoms of S,
    in S's order, that no test A \= P rules out; the native store
    (cpp/src/native/store.cpp, frame_list) does that in C++ instead of
    running the clause atom by atom, and runs only the rest of the
    axiom (the effects) in Prolog.  The atoms and their order are those
    the clause gives.

    A fluent's axiom has such a frame when the last of its clauses that
    can apply to do(A, S) is F(X1, ..., Xn, do(A, S)) :- [Effects ;]
    Frame, with X1, ..., Xn, A and S distinct variables and Frame the
    conjunction F(X1, ..., Xn, S), A \= P1, ..., A \= Pk (or \+ A = Pi,
    not(A = Pi)), each Pi an action whose arguments are X's, variables
    of Pi alone, atoms or integers.  The effects are the clauses before
    it and Effects, asserted as the predicate '$golem_effects_F_n'.  The
    guard golem_observation puts on every such clause (\+ A = sensed(_,
    _)) is left out: the store runs the whole axiom for sensed actions.
*/
:- module(golem_frame_axioms,
          [ frame_axiom/3,            % +Module, +Name/Arity, -Frame
            effect_rules/3            % +Module, +Name/Arity, -Rules
          ]).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(occurs), [sub_var/2]).

%!  frame_axiom(+Module, +Name/Arity, -Frame) is det.
%
%   Frame is frame(Effects, Guards, Actions) when the axiom of the
%   primitive fluent Name/Arity (Arity without the situation) of Module
%   ends in a frame, and none otherwise.  Effects is the name of the
%   predicate (Arity + 1 arguments, in Module) of the axiom's other
%   clauses, or none when there are none; Guards is a list of
%   guard(Name, Args), one for each test A \= P, Name being P's and Args
%   P's arguments as head(I) (the fluent's I-th argument), fresh(K) (the
%   K-th variable of P alone) or value(C) (an atom or integer).  Actions
%   is the sorted list of the Name/Arity of the actions for which the
%   effects can have a solution, or any (see effect_actions/2).
frame_axiom(Module, Name/Arity, Frame) :-
    (   frame_parts(Module, Name/Arity, EffectClauses, Guards)
    ->  Arity1 is Arity + 1,
        effects_predicate(Module, Name, Arity1, EffectClauses, Effects),
        effect_actions(EffectClauses, Actions),
        Frame = frame(Effects, Guards, Actions)
    ;   Frame = none
    ).

%   The axiom of Name/Arity ends in a frame with these Guards; its
%   EffectClauses (Head-Body pairs) are the clauses before it and the
%   frame clause's other disjuncts.
frame_parts(Module, Name/Arity, EffectClauses, Guards) :-
    Arity1 is Arity + 1,
    functor(Head, Name, Arity1),
    findall(Head-Body, clause(Module:Head, Body), Clauses0),
    include(may_apply_to_successor(Arity1), Clauses0, Clauses),
    append(EffectClauses0, [Last], Clauses),
    frame_clause(Last, Arity, EffectBody, Guards),
    (   EffectBody == none
    ->  EffectClauses = EffectClauses0
    ;   Last = LastHead-_,
        append(EffectClauses0, [LastHead-EffectBody], EffectClauses)
    ).

%!  effect_rules(+Module, +Name/Arity, -Rules) is det.
%
%   Rules is rules(List) when the effects of the frame of the primitive
%   fluent Name/Arity (frame_axiom/3) can be given without running them:
%   each of their paths unifies the action with a pattern and then asks
%   primitive fluents of the situation before it, so the native store
%   gives their solutions from that situation's atoms, in the order and
%   with the repetitions Prolog gives them (cpp/src/native/store.cpp,
%   native_effects).  Otherwise (and with no frame or no effects) none.
%
%   A rule is rule(action(P, PArgs), Literals, Head): the action P with
%   arguments PArgs, then each fluent(G, GArgs) of Literals in order, and
%   then the atom with arguments Head is a solution.  Arguments are
%   var(K) (the rule's K-th variable, bound where it is first met) or
%   value(C) (an atom or integer).  The paths are the clauses in order,
%   each clause's disjuncts in order, and within a disjunct the
%   alternatives of its first goal, a unification of the action (or a
%   disjunction of them): at most one solution each, so the literals
%   after it are asked in Prolog's order.
effect_rules(Module, Name/Arity, Rules) :-
    (   frame_parts(Module, Name/Arity, EffectClauses, _),
        EffectClauses \== [],
        maplist(clause_rules(Module), EffectClauses, RuleLists)
    ->  append(RuleLists, List),
        Rules = rules(List)
    ;   Rules = none
    ).

clause_rules(Module, Head-Body, Rules) :-
    Head =.. [_|HeadArgs],
    append(Xs, [Situation], HeadArgs),
    nonvar(Situation),
    Situation = do(A, S),
    var(S),
    (   var(A)
    ->  without_sensing_guard(Body, A, Body1),
        disjuncts(Body1, Paths),
        foldl(path_rules(Module, A, S, Xs), Paths, Rules, [])
    ;   callable(A),
        conjuncts(Body, Goals0),
        exclude(==(true), Goals0, Goals),
        path_rule(Module, A, S, Xs, A, Goals, Rule),
        Rules = [Rule]
    ).

%   The disjuncts of a body, in order (an if-then-else is not one).
disjuncts(Body, Paths) :-
    (   nonvar(Body),
        Body = (B1 ; B2),
        \+ B1 = (_ -> _),
        \+ B1 = (_ *-> _)
    ->  disjuncts(B1, Paths1),
        disjuncts(B2, Paths2),
        append(Paths1, Paths2, Paths)
    ;   Paths = [Body]
    ).

%   A path: a unification of A, or a disjunction of them, then literals.
path_rules(Module, A, S, Xs, Path, Rules0, Rules) :-
    conjuncts(Path, [First|Literals]),
    disjuncts(First, Unifications),
    foldl(unification_rule(Module, A, S, Xs, Literals), Unifications, Rules0, Rules).

unification_rule(Module, A, S, Xs, Literals, Unification, [Rule|Rules], Rules) :-
    nonvar(Unification),
    (   Unification = (A1 = P) ; Unification = (P = A1) ),
    A1 == A,
    nonvar(P),
    callable(P),
    path_rule(Module, A, S, Xs, P, Literals, Rule).

path_rule(Module, A, S, Xs, P, Goals, rule(action(Name, PSpecs), Literals, HeadSpecs)) :-
    (   var(A)                                   % A = P in the body; else P is the head's action
    ->  \+ sub_var(A, P-Goals-Xs)
    ;   true
    ),
    maplist(literal(Module, S), Goals, LiteralTerms),
    P =.. [Name|PArgs],
    term_variables(P-LiteralTerms, Vars),
    term_variables(Xs, HeadVars),
    forall(member(V, HeadVars), ( member(W, Vars), W == V )),   % the head is bound at the end
    maplist(argument_spec(Vars), PArgs, PSpecs),
    maplist(literal_spec(Vars), LiteralTerms, Literals),
    maplist(argument_spec(Vars), Xs, HeadSpecs).

%   G(T1, ..., Tn, S) for a primitive fluent G that answers at a native
%   situation by the store's atoms alone (its first clause there, and its
%   only one): G(T1, ..., Tn) is the literal.
literal(Module, S, Goal, Literal) :-
    nonvar(Goal),
    compound(Goal),
    Goal =.. [Name|Args],
    append(Terms, [S1], Args),
    S1 == S,
    \+ sub_var(S, Terms),
    length(Args, Arity1),
    functor(Native, Name, Arity1),
    arg(Arity1, Native, '$golem_sit'(_)),
    findall(Body, clause(Module:Native, Body), [Body]),
    Body = golem_native:golem_native_holds(_, _),
    Literal =.. [Name|Terms].

literal_spec(Vars, Literal, fluent(Name, Specs)) :-
    Literal =.. [Name|Args],
    maplist(argument_spec(Vars), Args, Specs).

argument_spec(Vars, Arg, Spec) :-
    (   var(Arg)
    ->  once(( nth1(K, Vars, V), V == Arg )),
        Spec = var(K)
    ;   ( atom(Arg) ; integer(Arg) )
    ->  Spec = value(Arg)
    ).

%!  effect_actions(+Clauses, -Actions) is det.
%
%   Actions is the sorted list of the Name/Arity of the actions A for
%   which the effect clauses (Head-Body pairs, Head's last argument the
%   situation) can have a solution at do(A, S), or any.  A clause counts
%   for the action in its head, do(P, _), or else for the action its body
%   unifies A with first on every path (A = P, P = A; a disjunction
%   counts for its branches', a conjunction for its first goal's, after
%   the sensing guard): for any other action the clause fails there,
%   having run nothing else.  Anything else counts for any action.  So the
%   store need not run the effects for an action not in the list
%   (cpp/src/native/store.cpp, frame_list).
effect_actions(Clauses, Actions) :-
    foldl(clause_actions, Clauses, [], Actions0),
    (   Actions0 == any
    ->  Actions = any
    ;   sort(Actions0, Actions)
    ).

clause_actions(Head-Body, Actions0, Actions) :-
    functor(Head, _, Arity1),
    arg(Arity1, Head, Situation),
    (   nonvar(Situation),
        Situation = do(A, _)
    ->  (   var(A)
        ->  first_actions(Body, A, Found)
        ;   callable(A)
        ->  functor(A, Name, Arity),
            Found = [Name/Arity]
        ;   Found = any
        )
    ;   Found = any
    ),
    union_of_actions(Actions0, Found, Actions).

%   The actions Body unifies A with before anything else, on every path.
first_actions(Body, A, Actions) :-
    (   var(Body)
    ->  Actions = any
    ;   Body = (B1 ; B2),
        \+ B1 = (_ -> _),
        \+ B1 = (_ *-> _)
    ->  first_actions(B1, A, Actions1),
        first_actions(B2, A, Actions2),
        union_of_actions(Actions1, Actions2, Actions)
    ;   Body = (Guard, Rest),
        sensing_guard(Guard, A)
    ->  first_actions(Rest, A, Actions)
    ;   Body = (First, _)
    ->  first_actions(First, A, Actions)
    ;   ( Body = (A1 = P) ; Body = (P = A1) ),
        A1 == A,
        nonvar(P),
        callable(P)
    ->  functor(P, Name, Arity),
        Actions = [Name/Arity]
    ;   Actions = any
    ).

%   \+ A = sensed(_, _), which golem_observation puts on every clause.
sensing_guard(Guard, A) :-
    nonvar(Guard),
    Guard = (\+ Unification),
    nonvar(Unification),
    Unification = (A1 = Sensed),
    A1 == A,
    nonvar(Sensed),
    Sensed = sensed(V1, V2),
    var(V1),
    var(V2).

union_of_actions(Actions1, Actions2, Actions) :-
    (   ( Actions1 == any ; Actions2 == any )
    ->  Actions = any
    ;   append(Actions1, Actions2, Actions)
    ).

%   A clause whose situation argument can be do(A, S) for an action of
%   the domain (not s0, a native situation or a sensed action).
may_apply_to_successor(Arity1, Head-_) :-
    arg(Arity1, Head, Situation),
    (   var(Situation)
    ->  true
    ;   Situation = do(Action, _),
        \+ ( nonvar(Action), Action = sensed(_, _) )
    ).

%   F(X1, ..., Xn, do(A, S)) :- [Effects ;] Frame.
frame_clause(Head-Body0, Arity, EffectBody, Guards) :-
    Head =.. [Name|HeadArgs],
    append(Xs, [Situation], HeadArgs),
    nonvar(Situation),
    Situation = do(A, S),
    append(Xs, [A, S], Vars),
    maplist(var, Vars),
    sort(Vars, Distinct),
    length(Vars, N),
    length(Distinct, N),
    without_sensing_guard(Body0, A, Body),
    (   Body = (Effects ; FrameBody),
        \+ Effects = (_ -> _),
        \+ Effects = (_ *-> _)
    ->  EffectBody = Effects
    ;   FrameBody = Body,
        EffectBody = none
    ),
    conjuncts(FrameBody, [Persist|Tests]),
    append(Xs, [S0], PersistArgs),
    Persist =.. [Name|PersistArgs],
    S0 == S,
    length(Xs, Arity),
    maplist(guard(A, S, Xs), Tests, Guards).

%   golem_observation guards each clause of a fluent against sensed
%   actions; the store never takes the frame for those.
without_sensing_guard(Body0, A, Body) :-
    (   Body0 = (Guard, Body),
        sensing_guard(Guard, A)
    ->  true
    ;   Body = Body0
    ).

conjuncts(Goal, Goals) :-
    phrase(conjuncts(Goal), Goals).

conjuncts(Goal) -->
    (   { nonvar(Goal), Goal = (G1, G2) }
    ->  conjuncts(G1),
        conjuncts(G2)
    ;   [Goal]
    ).

%   A \= P, \+ A = P or not(A = P): the guard(Name, Args) of P.
guard(A, S, Xs, Test, guard(Name, Args)) :-
    nonvar(Test),
    tested_pattern(Test, A1, P),
    A1 == A,
    callable(P),
    \+ sub_var(A, P),
    \+ sub_var(S, P),
    P =.. [Name|PArgs],
    term_variables(P, PVars),
    exclude(is_head_variable(Xs), PVars, Fresh),
    maplist(guard_argument(Xs, Fresh), PArgs, Args).

tested_pattern(A \= P, A, P).
tested_pattern(\+ Unification, A, P) :- nonvar(Unification), Unification = (A = P).
tested_pattern(not(Unification), A, P) :- nonvar(Unification), Unification = (A = P).

is_head_variable(Xs, V) :-
    member(X, Xs),
    X == V,
    !.

guard_argument(Xs, Fresh, Arg, Spec) :-
    (   var(Arg)
    ->  (   nth1(I, Xs, X), X == Arg
        ->  Spec = head(I)
        ;   nth1(K, Fresh, F), F == Arg
        ->  Spec = fresh(K)
        )
    ;   ( atom(Arg) ; integer(Arg) )
    ->  Spec = value(Arg)
    ).

%   The effects, asserted once into Module (their clauses in order).
effects_predicate(_, _, _, [], none) :- !.
effects_predicate(Module, Name, Arity1, Clauses, Effects) :-
    format(atom(Effects), "$golem_effects_~w_~d", [Name, Arity1]),
    with_mutex(golem_frame_axioms,              % threads may start the store of one domain together
               (   current_predicate(Module:Effects/Arity1)
               ->  true
               ;   forall(member(Head-Body, Clauses),
                          (   Head =.. [_|Args],
                              EffectHead =.. [Effects|Args],
                              assertz(Module:(EffectHead :- Body))
                          ))
               )).
