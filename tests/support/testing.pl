/*  golem_testing: Prolog-side helpers of the C++ test suite.

    Goals in tests are written with the semantics' predicates (trans/5,
    final/3, holds/3, offline/4, ...) and may mention the variable Ctx,
    which is bound to a context for the domain under test.
*/
:- module(golem_testing, [test_solutions/5, test_variant/3, test_differential/7, test_stack_limit/2,
                          witness_follows_listing/3]).

:- use_module(differential).
:- use_module(check_memo_differential).
:- use_module(verify_brute_force).

:- initialization(see_semantics).

see_semantics :-
    forall(member(M, [golem_syntax, golem_context, golem_evaluator, golem_conditions,
                      golem_transitions, golem_interpreters, golem_lookahead, golem_monitor,
                      golem_recovery, golem_programs, golem_verify, golem_check_memo]),
           add_import_module(golem_testing, M, end)).

%!  test_solutions(+Domain, +Text, +OptionsText, -Count, -Solutions) is det.
%
%   Text is "Template, Goal"; Solutions are the instances of Template
%   for each solution of Goal, as writeq strings, in order.
test_solutions(Domain, Text, OptionsText, Count, Solutions) :-
    format(string(Wrapped), "t(~w)", [Text]),
    term_string(t(Template, Goal), Wrapped, [module(Domain), variable_names(Names)]),
    term_string(Options, OptionsText, [module(Domain)]),
    (   memberchk('Ctx'=Ctx, Names)
    ->  golem_context([domain(Domain)|Options], Ctx)
    ;   true
    ),
    findall(String, (call(Goal), format(string(String), "~q", [Template])), Solutions),
    length(Solutions, Count).

%!  witness_follows_listing(+Witness, +Ctx, -Count) is semidet.
%
%   Each of Witness's Count steps is the step the listing's search takes
%   (cautious_step/7 given no witness) from the configuration before it:
%   the same program, up to variable renaming, and the same history.
witness_follows_listing(witness(P, S, _, Steps), Ctx, Count) :-
    witness_steps_follow(Steps, P, S, Ctx, 0, Count).

witness_steps_follow([], _, _, _, Count, Count).
witness_steps_follow([step(P1, S1, _)|Steps], P, S, Ctx, Count0, Count) :-
    copy_term(P, Searched),                 % the search binds nothing of the witness
    cautious_step(Searched, S, none, Q1, U1, _, Ctx),
    Q1 =@= P1,
    situation_actions(S1, History, Ctx),
    situation_actions(U1, History, Ctx),
    Count1 is Count0 + 1,
    witness_steps_follow(Steps, P1, S1, Ctx, Count1, Count).

%!  test_variant(+Domain, +ActualText, +ExpectedText) is semidet.
%
%   The two texts denote variant terms (equal up to variable names).
test_variant(Domain, ActualText, ExpectedText) :-
    term_string(Actual, ActualText, [module(Domain)]),
    term_string(Expected, ExpectedText, [module(Domain)]),
    Actual =@= Expected.

%!  test_differential(+Domain, +FirstSeed, +Count, +MaxLength, +Order, -Ok, -Report) is det.
%
%   Runs golem_differential:differential_check/6 in Order (lists_first
%   or atoms_first); Ok is true or false and Report says what was
%   compared, or the first difference.
test_differential(Domain, First, Count, MaxLength, Order, Ok, Report) :-
    differential_check(Domain, First, Count, MaxLength, Order, Result),
    (   Result = ok(Queries)
    ->  Ok = true,
        format(string(Report), "~d histories, ~d queries compared", [Count, Queries])
    ;   Ok = false,
        format(string(Report), "~q", [Result])
    ).

%!  test_stack_limit(+New, -Old) is det.
%
%   This thread's Prolog stack limit becomes New bytes; Old is what it was.
test_stack_limit(New, Old) :-
    current_prolog_flag(stack_limit, Old),
    set_prolog_flag(stack_limit, New).
