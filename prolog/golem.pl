/*  golem: the paper's predicates at a plain swipl prompt.

        swipl prolog/golem.pl domains/blocks/blocks.pl
        ?- onlineEM((tower : ?(goal)), s0, S).

    A thin front over the semantics modules in golem/: the domain is the
    one loaded into module user, and the paper's names take the paper's
    arities: trans/4, final/2, holds/2, offline/3 (Do), online/3 and
    onlineEM/3 (cautious, as in Section 5; brave_online/3 and
    brave_onlineEM/3 are the brave ones), transEM/4 and monitor/4.  The
    monitor asks for exogenous programs at the paper's prompt and prints
    its trace as the paper does (Section 5.2).  onlineEM/4 takes options
    (see golem_context/2) for another mode, domain module or bound.
*/
:- module(golem,
          [ trans/4,
            final/2,
            holds/2,
            offline/3,
            online/3,
            brave_online/3,
            cautious_online/3,
            transEM/4,
            monitor/4,
            onlineEM/3,
            brave_onlineEM/3,
            cautious_onlineEM/3,
            onlineEM/4,
            op(800, xfy, &),
            op(850, xfy, v),
            op(870, xfy, =>),
            op(880, xfy, <=>)
          ]).

:- use_module(golem/syntax).
:- use_module(golem/context).
:- use_module(golem/domain).
:- use_module(golem/programs).
:- use_module(golem/conditions).
:- use_module(golem/transitions).
:- use_module(golem/interpreters).
:- use_module(golem/monitor, [monitor/5]).

%!  prompt_context(+Options, -Ctx) is det.
%
%   The context of the prompt: domain user unless Options say otherwise,
%   exogenous programs from the interactive prompt, trace on output.
prompt_context(Options, Ctx) :-
    option_domain(Options, Domain),
    prepare_domain(Domain),
    golem_context([ exogenous(golem:prompt_exogenous(Domain)),
                    observer(golem:print_event)
                  | Options ], Ctx).

option_domain(Options, Domain) :-
    (   memberchk(domain(Domain), Options)
    ->  true
    ;   Domain = user
    ).

context(Options, Ctx) :-
    option_domain(Options, Domain),
    prepare_domain(Domain),
    golem_context(Options, Ctx).

trans(P, S, P1, S1) :- context([], C), golem_transitions:trans(P, S, P1, S1, C).
final(P, S) :- context([], C), golem_transitions:final(P, S, C).
holds(Cond, S) :- context([], C), golem_conditions:holds(Cond, S, C).
offline(P, S, Sf) :- context([], C), golem_interpreters:offline(P, S, Sf, C).
online(P, S, Sf) :- cautious_online(P, S, Sf).
cautious_online(P, S, Sf) :-
    context([mode(cautious)], C), golem_interpreters:online(P, S, Sf, C).
brave_online(P, S, Sf) :-
    context([mode(brave)], C), golem_interpreters:online(P, S, Sf, C).
transEM(P, S, P1, S1) :-
    prompt_context([], C), golem_monitor:transEM(P, S, P1, S1, C).
monitor(P, S, P1, S1) :-
    prompt_context([], C), golem_monitor:monitor(P, S, P1, S1, C).

onlineEM(P, S, Sf) :- onlineEM(P, S, Sf, []).
cautious_onlineEM(P, S, Sf) :- onlineEM(P, S, Sf, [mode(cautious)]).
brave_onlineEM(P, S, Sf) :- onlineEM(P, S, Sf, [mode(brave)]).

%!  onlineEM(+Prog, +S0, -Sf, +Options) is semidet.
onlineEM(P, S, Sf, Options) :-
    prompt_context(Options, C),
    golem_monitor:onlineEM(P, S, Sf, C).

%!  prompt_exogenous(+Domain, +S, -Exo) is det.
%
%   The paper's prompt: reads one exogenous program (a term ending with
%   a full stop) from the terminal; end of input means noOp.  A program
%   that is not valid for the domain is refused and asked for again.
prompt_exogenous(Domain, S, Exo) :-
    format(">Enter: an exogenous program or noOp if none occurs.~n"),
    catch(read_term(user_input, Term, [module(Domain)]), E, true),
    (   nonvar(E)
    ->  print_message(error, E),
        prompt_exogenous(Domain, S, Exo)
    ;   Term == end_of_file
    ->  Exo = noOp
    ;   Term == noOp
    ->  Exo = noOp
    ;   catch(check_program(Term, Domain, exogenous), E2, true),
        (   var(E2)
        ->  Exo = Term
        ;   E2 = error(golem_error(_, Why), _)
        ->  format("Refused: ~w~n", [Why]),
            prompt_exogenous(Domain, S, Exo)
        ;   throw(E2)
        )
    ).

%!  print_event(+Event) is det.
%
%   The trace of Section 5.2.
print_event(step(Prog, _, S)) :-
    program_text(Prog, Text),
    format("Program state = ~w~nCurrent situation: ~q~n", [Text, S]).
print_event(exogenous(_, no_exogenous)).
print_event(exogenous(_, irrelevant(_))) :-
    format("No recovery necessary. Proceeding with the next step of program.~n").
print_event(exogenous(_, recovered(_, _, Prog, _))) :-
    program_text(Prog, Text),
    format("Start recovering...~nNew program = ~w~n", [Text]).
print_event(exogenous(_, unrecoverable(_, Why))) :-
    format("Start recovering...~nNo recovery plan (~w): the program cannot be completed.~n", [Why]).
print_event(exogenous(_, impossible(Why))) :-
    format("Refused: ~w; the model is left as it was.~n", [Why]).
