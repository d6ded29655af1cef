/*  golem_guards: what the execution monitor guards.

    Not in the paper, which monitors programs that terminate: its
    Relevant (Section 4.2) asks whether the whole remaining program still
    has a terminating off-line execution, and its cautious interpreter
    (Section 3) steps only when it does.  A reactive program
    (prioritized_interrupts, a while(true, ...) loop) never terminates, so
    that question is always "no".  Such programs say where termination
    matters with IndiGolog's search blocks, search(P): P must be carried
    out to its end.

    The guards of a remaining program are therefore
      - the whole program, when it has no search block anywhere (in it or
        in the bodies of the procedures it can call): the paper's monitor,
        unchanged;
      - otherwise its search blocks in progress: each outermost
        search(P) that can make the next step or already made one, i.e.
        found through the first part of a sequence (and its second part
        once the first is final), both branches of conc and pconc, and
        nothing else (a search block in the body of a loop, a branch of a
        choice, or an interrupt not yet fired has not started).

    Relevant holds when some guard's remainder P has no terminating
    off-line execution from the disturbed situation, and Recover prefixes
    each such P with its own shortest plan: search(P) becomes
    search(Plan : P).  To a search block, a step of another branch of
    the program happened outside it, as an exogenous action did: so with
    search blocks the monitor checks its blocks after every step, also
    when nothing exogenous happened.  And the caution is where the blocks
    are: a step of search(P) is one after which P's rest terminates
    (IndiGolog's Trans), in either mode, and the rest of the program
    steps as the brave interpreter does (a cautious step over the whole
    program would ask a program that never ends to terminate).  With one
    search block around a whole program, search(P), this is the paper's
    cautious interpreter and monitor on P.
*/
:- module(golem_guards,
          [ guards/4,                 % +Prog, +S, -Guards, +Ctx
            has_search_block/2,       % +Prog, +Ctx
            has_interrupts/2,         % +Prog, +Ctx
            replace_block/4,          % +Prog, +Path, +Body, -Prog1
            procedure_constructs/2    % +Domain, -Kinds
          ]).

:- use_module(context).
:- use_module(constructs).
:- use_module(ground_memo).
:- use_module(declarations, [check_inferences/1]).
:- use_module(lookahead, [terminates/3, bounded_final/3]).
:- use_module(library(lists)).
:- use_module(library(apply)).

%!  guards(+Prog, +S, -Guards, +Ctx) is det.
%
%   Guards is whole (Prog has no search block: the paper's monitor) or
%   blocks(Blocks), Blocks a list of Path-P, one for each search block in
%   progress in (Prog, S), left to right: Path (argument positions from
%   the root of Prog) leads to search(P).
guards(Prog, S, Guards, Ctx) :-
    (   has_search_block(Prog, Ctx)
    ->  blocks_in_progress(Prog, S, [], Ctx, Blocks, []),
        Guards = blocks(Blocks)
    ;   Guards = whole
    ).

blocks_in_progress(P, _, _, _, Blocks, Blocks) :-
    var(P),
    !.
blocks_in_progress(search(P), _, Rev, _, [Path-P|Blocks], Blocks) :- !,
    reverse(Rev, Path).
blocks_in_progress(P1 : P2, S, Rev, Ctx, Blocks0, Blocks) :- !,
    blocks_in_progress(P1, S, [1|Rev], Ctx, Blocks0, Blocks1),
    (   \+ \+ bounded_final(P1, S, Ctx)
    ->  blocks_in_progress(P2, S, [2|Rev], Ctx, Blocks1, Blocks)
    ;   Blocks1 = Blocks
    ).
blocks_in_progress(P, S, Rev, Ctx, Blocks0, Blocks) :-
    concurrent(P, P1, P2),
    !,
    blocks_in_progress(P1, S, [1|Rev], Ctx, Blocks0, Blocks1),
    blocks_in_progress(P2, S, [2|Rev], Ctx, Blocks1, Blocks).
blocks_in_progress(_, _, _, _, Blocks, Blocks).

concurrent(conc(P1, P2), P1, P2).
concurrent(pconc(P1, P2), P1, P2).

%!  has_search_block(+Prog, +Ctx) is semidet.
%
%   A search block occurs in Prog or in the body of a procedure Prog can
%   call (directly or through other procedures).
has_search_block(Prog, Ctx) :-
    reaches(search_block, Prog, Ctx).

%!  has_interrupts(+Prog, +Ctx) is semidet.
%
%   An interrupt (which never terminates) occurs in Prog or a procedure
%   it can call.
has_interrupts(Prog, Ctx) :-
    reaches(interrupts, Prog, Ctx).

search_block(search(_)).

interrupts(interrupt(_, _)).
interrupts(interrupt(_, _, _)).
interrupts(prioritized_interrupts(_)).

%   A construct Kind names occurs in Prog or the procedures it can call.
%   The domain's proc/2 is asked within the context's inference budget,
%   as a Trans step asks it.  When no procedure of the domain reaches
%   Kind (noted as it loaded: procedure_constructs/2), Prog alone is
%   looked into: the monitor asks this at every step, more than once of
%   one remaining program, so the answer is kept (golem_ground_memo).
reaches(Kind, Prog, Ctx) :-
    ctx_domain(Ctx, D),
    catch(D:'$golem_procedure_constructs'(Kinds), _, fail),
    \+ memberchk(Kind, Kinds),
    !,
    table_generation(Rows),
    memo_answer(reaches, reaches(Rows, Kind, Prog), true, reachable(Kind, [Prog], no_procedures, [])).
reaches(Kind, Prog, Ctx) :-
    ctx_domain(Ctx, D),
    ctx_budget(Ctx, budget(_, _, Inferences)),
    call_with_inference_limit(reachable(Kind, [Prog], D, []), Inferences, Result),
    (   Result == inference_limit_exceeded
    ->  format(string(Message),
               "looking through the program's procedures did not end within the inference budget of ~d (does proc/2 loop?)",
               [Inferences]),
        throw(error(golem_error(budget, Message), _))
    ;   true
    ).

%   A worklist of programs still to look into; Seen, the procedures whose
%   bodies are already on it (each body is looked into once).
reachable(Kind, [P|Ps], D, Seen) :-
    (   var(P)
    ->  reachable(Kind, Ps, D, Seen)
    ;   call(Kind, P)
    ->  true
    ;   program_construct(P)
    ->  construct(P, Kinds),
        P =.. [_|Arguments],
        foldl(subprograms, Kinds, Arguments, Ps, Ps1),
        reachable(Kind, Ps1, D, Seen)
    ;   D \== no_procedures,
        callable(P),
        functor(P, Name, Arity),
        \+ memberchk(Name/Arity, Seen),
        findall(Body, catch(D:proc(P, Body), _, fail), Bodies),   % the call's own arguments: a rule may need them
        Bodies \== []
    ->  append(Bodies, Ps, Ps1),
        reachable(Kind, Ps1, D, [Name/Arity|Seen])
    ;   reachable(Kind, Ps, D, Seen)
    ).

%!  procedure_constructs(+Domain, -Kinds) is det.
%
%   Kinds are those of search_block and interrupts that some procedure
%   of Domain reaches (through the procedures its body calls).  A walk
%   that does not end within the check budget counts as reaching both:
%   the monitor's own walk then says so, under the run's budget.  So do
%   procedures written as rules: what a rule's body is depends on the
%   arguments of each call, which only the monitor's walk knows.
procedure_constructs(D, Kinds) :-
    (   clause(D:proc(_, _), Condition),
        Condition \== true
    ->  Kinds = [search_block, interrupts]
    ;   check_inferences(Limit),
        findall(Kind,
                ( member(Kind, [search_block, interrupts]),
                  call_with_inference_limit(procedures_reach(Kind, D), Limit, _)
                ),
                Kinds)
    ).

procedures_reach(Kind, D) :-
    findall(Body, catch(D:proc(_, Body), _, fail), Bodies),
    reachable(Kind, Bodies, D, []).

subprograms(program, P, Ps, [P|Ps]) :- !.
subprograms(programs, List, Ps, Ps1) :-
    is_list(List),
    !,
    append(List, Ps, Ps1).
subprograms(_, _, Ps, Ps).

%!  replace_block(+Prog, +Path, +Body, -Prog1) is det.
%
%   Prog1 is Prog with the search block at Path replaced by
%   search(Body).
replace_block(_, [], Body, search(Body)).
replace_block(Prog, [I|Path], Body, Prog1) :-
    compound_name_arguments(Prog, Name, Arguments),
    nth1(I, Arguments, Sub, Others),
    replace_block(Sub, Path, Body, Sub1),
    nth1(I, Arguments1, Sub1, Others),
    compound_name_arguments(Prog1, Name, Arguments1).
