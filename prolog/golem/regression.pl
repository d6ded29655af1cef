/*  golem_regression: the paper's fluent evaluator (Sections 2 and 5).

    A situation is the term do(A, S) itself, and a fluent query runs the
    domain's successor-state axioms as written, regressing down the
    history to the initial-situation clauses.  This is what the paper's
    Prolog implementation does; it is the reference every other
    evaluator is tested against.
*/
:- module(golem_regression, []).

:- use_module(context).

initial_situation(s0, _).

successor(A, S, do(A, S), _).

fluent_holds(F, S, Ctx) :-
    ctx_domain(Ctx, D),
    call(D:F, S).

last_action(do(A, S0), S, A, _) :-
    S0 == S.

situation_actions(S, Actions, _) :-
    history_actions(S, [], Actions).

history_actions(s0, Actions, Actions).
history_actions(do(A, S), Later, Actions) :-
    history_actions(S, [A|Later], Actions).

situation_recent(S, Limit, Recent, Length, _) :-
    newest_actions(S, Limit, [], Recent, 0, Taken, Rest),
    history_length(Rest, Taken, Length).

newest_actions(s0, _, Recent, Recent, Taken, Taken, s0).
newest_actions(do(A, S), Limit, Later, Recent, Taken0, Taken, Rest) :-
    (   Taken0 < Limit
    ->  Taken1 is Taken0 + 1,
        newest_actions(S, Limit, [A|Later], Recent, Taken1, Taken, Rest)
    ;   Recent = Later, Taken = Taken0, Rest = do(A, S)
    ).

history_length(s0, Length, Length).
history_length(do(_, S), Length0, Length) :-
    Length1 is Length0 + 1,
    history_length(S, Length1, Length).

situation_term(S, S, _).
