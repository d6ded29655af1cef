/*  golem_transitions: Trans and Final, the single-step semantics of
    Section 2.1 of the paper.

    trans(Prog, S, Prog1, S1, Ctx): configuration (Prog, S) can evolve in
    one step to (Prog1, S1).  final(Prog, S, Ctx): (Prog, S) may legally
    terminate.  The axioms are the paper's, one clause each, for nil,
    primitive actions, ?(C), P1 : P2, P1 | P2, pi(V, P) and star(P), plus
    procedure calls (the extended version of the paper's reference [8]:
    a call steps as its body does) and Golog's if(C, P1, P2) and
    while(C, P) with their ConGolog transition axioms (the condition is
    evaluated as part of the first step of the chosen branch, not as a
    step of its own).

    Programs are data.  A term that is none of the constructs is a
    procedure call when the domain has proc(Term, Body), and an action
    otherwise.

    if and while mean what they mean in Reiter's Golog: if(C, P1, P2) is
    (?(C) : P1) | (?(neg(C)) : P2) and while(C, P) is star(?(C) : P) :
    ?(neg(C)), with the test folded into the branch's first step.  A
    condition with free variables (under pi) is a test that binds them:
    the then-branch is taken once for each way C holds, the else-branch
    only when C holds in no way.  For a ground condition this is the
    listing's if-then-else.

    ConGolog (De Giacomo, Lesperance & Levesque, "ConGolog, a concurrent
    programming language based on the situation calculus", AIJ 121,
    2000, Section 3): conc(P1, P2) interleaves its branches, P1's steps
    first; pconc(P1, P2) steps P2 only when P1 has no step; iconc(P)
    runs any number of copies of P concurrently.  Both concurrencies are
    final when both branches are, and iconc(P) always.  Interrupts are
    defined through while, if and pi, as ConGolog defines them:
        interrupt(C, P)     = while(R, if(C, P, ?(false)))
        interrupt(V, C, P)  = while(R, if(some(V, C), pi(V, ?(C) : P), ?(false)))
    where R is interrupts_running when the domain has such a fluent (so
    that an action can stop the interrupts, as in ConGolog) and true
    otherwise; prioritized_interrupts([I1, I2, ...]) is IndiGolog's
    pconc(I1, pconc(I2, ...)).  search(P) is IndiGolog's search operator
    (De Giacomo & Levesque's incremental interpreter): a step of P after
    which the rest of P still terminates off-line, Do as golem_lookahead
    answers it.
*/
:- module(golem_transitions,
          [ trans/5,                  % +Prog, +S, -Prog1, -S1, +Ctx
            final/3                   % +Prog, +S, +Ctx
          ]).

:- use_module(context).
:- use_module(evaluator).
:- use_module(conditions).
:- use_module(observation, [sensed_action/1]).
:- use_module(constructs).
:- use_module(lookahead, [terminates/3]).

%!  trans(+Prog, +S, -Prog1, -S1, +Ctx) is nondet.
%
%   One step of Prog in S, in the order the paper's clauses try them.
trans(P1 : P2, S, P1r : P2, S1, Ctx) :-
    trans(P1, S, P1r, S1, Ctx).
trans(P1 : P2, S, P, S1, Ctx) :-
    final(P1, S, Ctx),
    trans(P2, S, P, S1, Ctx).
trans(?(C), S, nil, S, Ctx) :-
    test_holds(C, S, Ctx).
trans(P1 | P2, S, P, S1, Ctx) :-
    (   trans(P1, S, P, S1, Ctx)
    ;   trans(P2, S, P, S1, Ctx)
    ).
trans(pi(V, P), S, P1, S1, Ctx) :-
    program_instance(V, _, P, P2),
    trans(P2, S, P1, S1, Ctx).
trans(star(P), S, P1 : star(P), S1, Ctx) :-
    trans(P, S, P1, S1, Ctx).
trans(if(C, P1, P2), S, P, S1, Ctx) :-
    (   test_holds(C, S, Ctx)
    *-> trans(P1, S, P, S1, Ctx)
    ;   trans(P2, S, P, S1, Ctx)
    ).
trans(while(C, P), S, P1 : while(C, P), S1, Ctx) :-
    test_holds(C, S, Ctx),
    trans(P, S, P1, S1, Ctx).
trans(conc(P1, P2), S, P, S1, Ctx) :-
    (   trans(P1, S, P1r, S1, Ctx),
        P = conc(P1r, P2)
    ;   trans(P2, S, P2r, S1, Ctx),
        P = conc(P1, P2r)
    ).
trans(pconc(P1, P2), S, P, S1, Ctx) :-
    (   trans(P1, S, P1r, S1, Ctx)
    *-> P = pconc(P1r, P2)
    ;   trans(P2, S, P2r, S1, Ctx),
        P = pconc(P1, P2r)
    ).
trans(iconc(P), S, conc(P1, iconc(P)), S1, Ctx) :-
    trans(P, S, P1, S1, Ctx).
trans(search(P), S, search(P1), S1, Ctx) :-
    trans(P, S, P1, S1, Ctx),
    terminates(P1, S1, Ctx).
trans(interrupt(C, P), S, P1, S1, Ctx) :-
    interrupts_definition(interrupt(C, P), Definition, Ctx),
    trans(Definition, S, P1, S1, Ctx).
trans(interrupt(V, C, P), S, P1, S1, Ctx) :-
    interrupts_definition(interrupt(V, C, P), Definition, Ctx),
    trans(Definition, S, P1, S1, Ctx).
trans(prioritized_interrupts(Is), S, P1, S1, Ctx) :-
    interrupts_definition(prioritized_interrupts(Is), Definition, Ctx),
    trans(Definition, S, P1, S1, Ctx).
trans('$program_variable'(Name, A), S, nil, S1, Ctx) :-
    variable_action(Name, A, Ctx),
    possible(A, S, Ctx),
    successor(A, S, S1, Ctx).
trans(Prog, S, P1, S1, Ctx) :-         % tried for every construct too: first-argument
    \+ program_construct(Prog),         % indexing cannot leave it out, so it asks once
    trans_call_or_action(Prog, S, P1, S1, Ctx).

%!  trans_call_or_action(+Prog, +S, -Prog1, -S1, +Ctx) is nondet.
%
%   One step of Prog, which is no construct: a procedure call steps as
%   its body does, an action is done.
trans_call_or_action(Call, S, P1, S1, Ctx) :-
    declared_procedure_body(Call, Body, Ctx),
    trans(Body, S, P1, S1, Ctx).
trans_call_or_action(A, S, nil, S1, Ctx) :-
    declared_action(A, Ctx),
    possible(A, S, Ctx),
    successor(A, S, S1, Ctx).

%!  final(+Prog, +S, +Ctx) is nondet.
%
%   (Prog, S) may terminate.  Primitive actions and tests are never
%   final, so they have no clause.
final(nil, _, _).
final(P1 : P2, S, Ctx) :-
    final(P1, S, Ctx),
    final(P2, S, Ctx).
final(P1 | P2, S, Ctx) :-
    (   final(P1, S, Ctx)
    ;   final(P2, S, Ctx)
    ).
final(pi(V, P), S, Ctx) :-
    \+ opens_with_test(P),              % no instance is final: none is made to find that out
    program_instance(V, _, P, P1),
    final(P1, S, Ctx).
final(star(_), _, _).
final(if(C, P1, P2), S, Ctx) :-
    (   test_holds(C, S, Ctx)
    *-> final(P1, S, Ctx)
    ;   final(P2, S, Ctx)
    ).
final(while(C, P), S, Ctx) :-
    (   \+ holds(C, S, Ctx)
    ;   final(P, S, Ctx)
    ).
final(conc(P1, P2), S, Ctx) :-
    final(P1, S, Ctx),
    final(P2, S, Ctx).
final(pconc(P1, P2), S, Ctx) :-
    final(P1, S, Ctx),
    final(P2, S, Ctx).
final(iconc(_), _, _).
final(search(P), S, Ctx) :-
    final(P, S, Ctx).
final(interrupt(C, P), S, Ctx) :-
    interrupts_definition(interrupt(C, P), Definition, Ctx),
    final(Definition, S, Ctx).
final(interrupt(V, C, P), S, Ctx) :-
    interrupts_definition(interrupt(V, C, P), Definition, Ctx),
    final(Definition, S, Ctx).
final(prioritized_interrupts(Is), S, Ctx) :-
    interrupts_definition(prioritized_interrupts(Is), Definition, Ctx),
    final(Definition, S, Ctx).
final(Call, S, Ctx) :-                 % tried for every construct too, as trans/5's last clause
    \+ program_construct(Call),
    declared_procedure_body(Call, Body, Ctx),
    final(Body, S, Ctx).

%   P is a test, or a sequence whose first part is one.  Whatever a pi's
%   variable stands for, no instance of such a P is final: a test has no
%   Final clause, and a sequence is final only when its first part is.
%   (The searches ask Final of every configuration they meet, and the
%   instance of a pi is a walk of its whole body.)
opens_with_test(P) :-
    nonvar(P),
    (   P = ?(_)
    ->  true
    ;   P = (P1 : _),
        opens_with_test(P1)
    ).

%!  interrupts_definition(+Prog, -Definition, +Ctx) is semidet.
%
%   Prog is an interrupt or a list of prioritized interrupts, which
%   ConGolog and IndiGolog define as Definition.
interrupts_definition(interrupt(C, P), while(R, if(C, P, ?(false))), Ctx) :-
    interrupts_running(Ctx, R).
interrupts_definition(interrupt(V, C, P), while(R, if(some(V, C), pi(V, ?(C) : P), ?(false))), Ctx) :-
    interrupts_running(Ctx, R).
interrupts_definition(prioritized_interrupts(Interrupts), Definition, _) :-
    prioritized_definition(Interrupts, Definition).

prioritized_definition([], nil).
prioritized_definition([I], I) :- !.
prioritized_definition([I|Is], pconc(I, Rest)) :-
    prioritized_definition(Is, Rest).

%   The condition under which interrupts run: the domain's fluent
%   interrupts_running if it has one, else always.
interrupts_running(Ctx, R) :-
    ctx_domain(Ctx, D),
    (   catch(( D:fluent(interrupts_running) ; D:defined_fluent(interrupts_running) ), _, fail)
    ->  R = interrupts_running
    ;   R = true
    ).

%!  test_holds(+Condition, +S, +Ctx) is nondet.
%
%   The test ?(C) succeeds once for each distinct way C holds.  A ground
%   condition has only one way, so it is asked once: repeating an
%   identical transition cannot change which one an interpreter commits
%   to, only how long it searches.
test_holds(C, S, Ctx) :-
    (   ground(C)
    ->  once(holds(C, S, Ctx))
    ;   holds(C, S, Ctx)
    ).

%!  variable_action(+Name, +Value, +Ctx) is semidet.
%
%   The pi variable Name, executed as a program, stands for Value, an
%   action of the domain (primitive or exogenous).  Anything else is an
%   error: a program reached through a variable was never checked
%   against the domain, so only actions may be reached that way.
variable_action(Name, Value, Ctx) :-
    (   nonvar(Value),
        action(Value, Ctx)
    ->  true
    ;   var(Value)
    ->  format(string(Message), "the pi variable ~q is executed as a program before a test binds it to an action", [Name]),
        throw(error(golem_error(program, Message), _))
    ;   format(string(Message), "the pi variable ~q is executed as a program, but it stands for ~q, which is not an action of the domain",
               [Name, Value]),
        throw(error(golem_error(program, Message), _))
    ).

%!  declared_procedure_body(+Call, -Body, +Ctx) is semidet.
%
%   Call, known to be no construct, is a call of a procedure of the
%   domain, with body Body (the actual parameters unified with the formal
%   ones).
declared_procedure_body(Call, Body, Ctx) :-
    ctx_domain(Ctx, D),
    D:proc(Call, Body).

%!  action(?A, +Ctx) is nondet.
%
%   A is an action of the domain: a primitive action of the robot, an
%   exogenous action of the world (exogenous programs are run by Trans
%   too), or a fictitious sensed/2 action (footnote 7).  A ground action
%   is accepted when the domain declares an action of its name and arity
%   (its precondition decides the rest); the free arguments of a
%   non-ground action are enumerated in the domain's declaration order.
%   Which actions a program may use is checked when it is read
%   (golem_programs), not here.
action(A, Ctx) :-
    \+ program_construct(A),
    declared_action(A, Ctx).

%!  declared_action(?A, +Ctx) is nondet.
%
%   As action/2, for an A known to be no construct.
declared_action(A, Ctx) :-
    (   sensed_action(A)
    ->  ground(A)
    ;   ctx_domain(Ctx, D),
        action_declaration(A, D, Declaration),
        (   ground(A)
        ->  true
        ;   call(Declaration, A)
        )
    ).

action_declaration(A, D, Declaration) :-
    functor(A, Name, Arity),
    functor(Pattern, Name, Arity),
    (   \+ \+ D:primitive_action(Pattern)
    ->  Declaration = D:primitive_action
    ;   \+ \+ D:exogenous_action(Pattern)
    ->  Declaration = D:exogenous_action
    ).
