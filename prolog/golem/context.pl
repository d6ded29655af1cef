/*  golem_context: the settings one monitored execution runs with.

    The paper's predicates take no such argument because its listing has
    one domain, one mode and one evaluator per Prolog process.  golem runs
    several domains and monitors in one process, so every semantic
    predicate carries a context term as its last argument: which domain
    module answers poss/2, the SSAs and proc/2; brave or cautious; which
    fluent evaluator; the recovery length bound; and, for the pure-Prolog
    onlineEM loop, where exogenous programs come from and who hears about
    each step.  The context is an immutable term: no global state.
*/
:- module(golem_context,
          [ golem_context/2,          % +Options, -Context
            ctx_domain/2,             % +Context, -Module
            ctx_mode/2,               % +Context, -brave|cautious
            ctx_evaluator/2,          % +Context, -EvaluatorModule
            ctx_max_recovery/2,       % +Context, -Bound
            ctx_exogenous/2,          % +Context, -Closure
            ctx_observer/2,           % +Context, -Closure
            ctx_recovery/2,           % +Context, -reference|fast|undo_first
            ctx_lookahead/2,          % +Context, -reference|complete
            ctx_budget/2,             % +Context, -budget(Nodes, Seconds, Inferences)
            ctx_with_evaluator/3      % +Context, +EvaluatorModule, -Context1
          ]).

:- use_module(library(option)).
:- use_module(library(error)).

%!  golem_context(+Options, -Context) is det.
%
%   Options:
%     - domain(Module)        module holding the domain (default user)
%     - mode(brave|cautious)  on-line interpreter (default cautious, as in
%                             the paper's Section 5)
%     - evaluator(Name)       fluent evaluator: regression (default) or
%                             native (golem_native)
%     - max_recovery(N)       longest recovery plan tried (default 3)
%     - exogenous(Closure)    call(Closure, S, Exo) yields the exogenous
%                             program after each step (default: noOp)
%     - observer(Closure)     call(Closure, Event) hears each event
%                             (default: nobody)
%     - recovery(How)         reference (the paper's iterative deepening
%                             over action sequences), fast (breadth-first
%                             over distinct world states: the same plan;
%                             the default) or undo_first (undo the
%                             disturbance when the domain says how, else
%                             fast)
%     - lookahead(How)        reference (the paper's depth-first Do) or
%                             complete (the same answers, and an answer
%                             also where depth-first search never returns;
%                             the default)
%     - recovery_nodes(N)     most situations one recovery may test, or
%                             configurations one complete termination
%                             check may visit (0: no limit; default
%                             1000000)
%     - recovery_seconds(T)   most seconds one recovery may take (0: no
%                             limit; the default)
%     - lookahead_inferences(N)  inferences the listing's depth-first
%                             search may use before the complete check
%                             takes over (default 5000000)
golem_context(Options, ctx(Domain, Mode, Evaluator, Bound, Exo, Observer,
                           search(Recovery, Lookahead, budget(Nodes, Seconds, Inferences)))) :-
    option(domain(Domain), Options, user),
    must_be(atom, Domain),
    option(mode(Mode), Options, cautious),
    must_be(oneof([brave, cautious]), Mode),
    option(evaluator(EvaluatorName), Options, regression),
    evaluator_module(EvaluatorName, Evaluator),
    option(max_recovery(Bound), Options, 3),
    must_be(nonneg, Bound),
    option(exogenous(Exo), Options, golem_context:no_exogenous),
    option(observer(Observer), Options, golem_context:no_observer),
    option(recovery(Recovery), Options, fast),
    must_be(oneof([reference, fast, undo_first]), Recovery),
    option(lookahead(Lookahead), Options, complete),
    must_be(oneof([reference, complete]), Lookahead),
    option(recovery_nodes(Nodes), Options, 1000000),
    must_be(nonneg, Nodes),
    option(recovery_seconds(Seconds), Options, 0),
    must_be(number, Seconds),
    option(lookahead_inferences(Inferences), Options, 5000000),
    must_be(positive_integer, Inferences),
    (   Seconds >= 0
    ->  true
    ;   domain_error(non_negative, Seconds)
    ).

%!  evaluator_module(+Name, -Module) is det.
%
%   The module implementing an evaluator (see golem_evaluator).
evaluator_module(Name, Module) :-
    must_be(oneof([regression, native]), Name),
    atom_concat(golem_, Name, Module).

ctx_domain(Ctx, Domain) :- arg(1, Ctx, Domain).
ctx_mode(Ctx, Mode) :- arg(2, Ctx, Mode).
ctx_evaluator(Ctx, Evaluator) :- arg(3, Ctx, Evaluator).
ctx_max_recovery(Ctx, Bound) :- arg(4, Ctx, Bound).
ctx_exogenous(Ctx, Closure) :- arg(5, Ctx, Closure).
ctx_observer(Ctx, Closure) :- arg(6, Ctx, Closure).
ctx_recovery(Ctx, How) :- arg(7, Ctx, search(How, _, _)).
ctx_lookahead(Ctx, How) :- arg(7, Ctx, search(_, How, _)).
ctx_budget(Ctx, Budget) :- arg(7, Ctx, search(_, _, Budget)).

%!  no_exogenous(+S, -Exo) is det.
%
%   The default source: nothing ever happens.
no_exogenous(_, noOp).

%!  no_observer(+Event) is det.
no_observer(_).

%!  ctx_with_evaluator(+Ctx, +EvaluatorModule, -Ctx1) is det.
%
%   Ctx1 is Ctx with another evaluator.
ctx_with_evaluator(Ctx, Evaluator, Ctx1) :-
    Ctx =.. [ctx, D, Mode, _|Rest],
    Ctx1 =.. [ctx, D, Mode, Evaluator|Rest].
