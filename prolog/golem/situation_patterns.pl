/*  golem_situation_patterns: domain clauses that take situations apart.

    Section 2 of the paper: a situation is a history, s0 or do(A, S).
    Golog domains in the style of Reiter's Knowledge in Action read that
    structure directly: a planner's pruning predicate
    badSituation(do(move(X, Y), S)) :- ..., or last(do(A, _), A).  The
    native evaluator (golem_native) represents situations as
    '$golem_sit'(Node), which unifies with neither do/2 nor s0, so such a
    clause would silently never apply.

    When a domain loads, every clause of a predicate other than a
    primitive fluent (whose axioms golem_native runs on do(A, Parent)
    itself) and golem's declarations is rewritten: a head argument do(A,
    S) or s0, and a body unification X = do(A, S) or X = s0, become calls
    of situation_do/3 and situation_initial/1, which take apart either
    representation.  On do/s0 terms they behave exactly as unification,
    so regression is unchanged.  A clause that compares situations some
    other way (==, \=, ...), or nests do/s0 inside another head argument,
    cannot be read natively: situation_pattern_problem/2 names it, and
    such a domain runs with regression.

    A domain with rewritten clauses is history-dependent: what holds can
    depend on the actions done, not only on the world they led to.  The
    searches that identify configurations by their world (fast recovery,
    the complete lookahead's breadth-first search) then identify them by
    their history instead (see history_dependent/1).
*/
:- module(golem_situation_patterns,
          [ situation_clause_expansion/3, % +Clause, +PrimitiveFluent, -Clause1
            situation_pattern_problem/2,  % +Module, -Problem
            history_dependent/1,          % +Module
            situation_do/3,               % ?S, ?A, ?S0
            situation_initial/1           % ?S
          ]).

:- use_module(library(lists)).
:- use_module(library(occurs), [sub_term/2]).
:- use_module(library(apply)).
:- use_module(clause_goals).
:- use_module(declarations, [declaration/3]).

%!  situation_do(?S, ?A, ?S0) is semidet.
%
%   S = do(A, S0), for S a do/2 term, a native situation, or unbound
%   (then S is bound to the do/2 term, as unification would).
situation_do(S, A, S0) :-
    (   var(S)
    ->  S = do(A, S0)
    ;   S = '$golem_sit'(Node)
    ->  golem_native:golem_native_parent(Node, Parent, A),
        S0 = '$golem_sit'(Parent)
    ;   S = do(A, S0)
    ).

%!  situation_initial(?S) is semidet.
%
%   S = s0, for S s0, the root of the native tree, or unbound.
situation_initial(S) :-
    (   var(S)
    ->  S = s0
    ;   S = '$golem_sit'(Node)
    ->  \+ golem_native:golem_native_parent(Node, _, _)
    ;   S == s0
    ).

%!  situation_clause_expansion(+Clause, +PrimitiveFluent, -Clause1) is semidet.
%
%   Clause1 is Clause with its situation patterns turned into calls;
%   fails when there is nothing to rewrite.  PrimitiveFluent is true for a
%   clause of a primitive fluent, whose head is left as it is (its s0 and
%   do(A, S) heads are the axioms golem_native runs on do/2 terms).
situation_clause_expansion(Clause, PrimitiveFluent, Clause1) :-
    clause_parts(Clause, Head, Body),
    \+ declaration_head(Head),
    (   PrimitiveFluent == true
    ->  Head1 = Head, HeadGoals = []
    ;   head_patterns(Head, Head1, HeadGoals)
    ),
    body_patterns(Body, Body1),
    (   HeadGoals == [], Body1 == Body
    ->  fail
    ;   foldl(conjoin_before, HeadGoals, Body1, Body2),
        Clause1 = (Head1 :- Body2)
    ).

clause_parts((Head :- Body), Head, Body) :- !, callable(Head).
clause_parts(Head, Head, true) :- callable(Head), \+ Head = (_ --> _).

% Predicates that hold actions, programs or declarations, not situations.
declaration_head(Head) :-
    functor(Head, Name, Arity),
    declaration(Name/Arity, _, no).

conjoin_before(Goal, Body, Body1) :-
    (   Body == true
    ->  Body1 = Goal
    ;   Body1 = (Goal, Body)
    ).

%   Each head argument that is a situation pattern becomes a variable and
%   the goals that take that variable apart (last goal first).
head_patterns(Head, Head1, Goals) :-
    Head =.. [Name|Args],
    foldl(head_argument, Args, Args1, [], Goals),
    Head1 =.. [Name|Args1].

head_argument(Arg, Arg1, Goals0, Goals) :-
    (   situation_pattern(Arg)
    ->  pattern_goals(Arg, Arg1, PatternGoals),
        reverse(PatternGoals, Reversed),
        append(Reversed, Goals0, Goals)
    ;   Arg1 = Arg,
        Goals = Goals0
    ).

situation_pattern(T) :-
    nonvar(T),
    (   T == s0
    ;   T = do(_, _)
    ).

%!  pattern_goals(+Pattern, -V, -Goals) is det.
%
%   Goals (in order) take V apart as Pattern says.
pattern_goals(Pattern, V, Goals) :-
    (   Pattern == s0
    ->  Goals = [golem_situation_patterns:situation_initial(V)]
    ;   Pattern = do(A, Inner),
        (   situation_pattern(Inner)
        ->  pattern_goals(Inner, V0, InnerGoals),
            Goals = [golem_situation_patterns:situation_do(V, A, V0)|InnerGoals]
        ;   Goals = [golem_situation_patterns:situation_do(V, A, Inner)]
        )
    ).

%   The body with X = Pattern (either way round) taken apart by calls.
body_patterns(Body, Body) :-
    var(Body),
    !.
body_patterns((A, B), (A1, B1)) :- !, body_patterns(A, A1), body_patterns(B, B1).
body_patterns((A ; B), (A1 ; B1)) :- !, body_patterns(A, A1), body_patterns(B, B1).
body_patterns((A -> B), (A1 -> B1)) :- !, body_patterns(A, A1), body_patterns(B, B1).
body_patterns((A *-> B), (A1 *-> B1)) :- !, body_patterns(A, A1), body_patterns(B, B1).
body_patterns(\+ A, \+ A1) :- !, body_patterns(A, A1).
body_patterns(not(A), not(A1)) :- !, body_patterns(A, A1).
body_patterns(X = Y, Goal) :-
    (   situation_pattern(Y), \+ situation_pattern(X)
    ->  Pattern = Y, V = X
    ;   situation_pattern(X), \+ situation_pattern(Y)
    ->  Pattern = X, V = Y
    ),
    !,
    pattern_goals(Pattern, V0, Goals),
    Goals = [_|_],
    list_conjunction([V = V0|Goals], Goal).
body_patterns(Goal, Goal).

list_conjunction([G], G) :- !.
list_conjunction([G|Gs], (G, C)) :- list_conjunction(Gs, C).

%!  situation_pattern_problem(+Module, -Problem) is semidet.
%
%   Problem names a clause of Module that reads a situation's structure
%   in a way the native evaluator cannot follow; fails when there is none.
situation_pattern_problem(Module, Problem) :-
    domain_clause(Module, Head, Body, Ref),
    clause_problem(Head, Body, Why),
    functor(Head, Name, Arity),
    (   clause_property(Ref, line_count(Line))
    ->  format(string(Place), " (the clause at line ~d)", [Line])
    ;   Place = ""
    ),
    format(string(Problem), "~w/~d~w: ~w", [Name, Arity, Place, Why]),
    !.

domain_clause(Module, Head, Body, Ref) :-
    current_predicate(Module:Name/Arity),
    functor(Head, Name, Arity),
    \+ predicate_property(Module:Head, imported_from(_)),
    \+ declaration_head(Head),
    clause(Module:Head, Body, Ref).

clause_problem(Head, _, Why) :-
    Head =.. [_|Args],
    member(Arg, Args),
    compound(Arg),
    \+ situation_pattern(Arg),
    sub_term(Sub, Arg),
    nonvar(Sub),
    situation_pattern(Sub),
    !,
    format(string(Why), "the head argument ~q holds a situation term inside another term, which native situations cannot match", [Arg]).
clause_problem(_, Body, Why) :-
    called_goal(Body, Goal),
    compound(Goal),
    Goal =.. [Op, X, Y],
    memberchk(Op, [==, \==, \=, =@=, \=@=, @<, @>, @=<, @>=]),
    ( situation_pattern(X) ; situation_pattern(Y) ),
    !,
    format(string(Why), "it compares a situation term with ~w (in ~q); native situations are not do/2 terms, so write the pattern in the head or with =",
           [Op, Goal]).


%!  history_dependent(+Module) is semidet.
%
%   Some clause of Module takes a situation apart (it was rewritten when
%   the domain loaded), so two situations with the same world may still
%   differ to the domain.
history_dependent(Module) :-
    catch(Module:'$golem_history_dependent'(true), _, fail).
