/*  golem_interpreters: Do and the on-line interpreters of Section 3.

    offline/4 is the paper's Do (Section 2.1, "Trans* and Do"): search
    for a terminating execution.  online/4 is the on-line interpreter:
    brave (commit to the first step Trans offers) or cautious (commit to
    the first step after which the rest still terminates off-line),
    according to the context's mode.  The cut in online/4 is the paper's
    point of commitment: a robot cannot undo what it has done.

    Whether the rest terminates off-line is golem_lookahead's question,
    answered there as the listing answers it (and, with the complete
    lookahead, also where the listing's search never returns).
*/
:- module(golem_interpreters,
          [ offline/4,                % +Prog, +S0, -Sf, +Ctx
            online/4,                 % +Prog, +S0, -Sf, +Ctx
            online_trans/5,           % +Prog, +S, -Prog1, -S1, +Ctx
            online_step/7             % +Prog, +S, +Witness0, -Prog1, -S1, -Witness, +Ctx
          ]).

:- use_module(context).
:- use_module(evaluator).
:- use_module(transitions).
:- use_module(lookahead, [cautious_step/7, terminates/3, bounded_trans/5]).
:- use_module(guards, [has_search_block/2]).

%!  offline(+Prog, +S0, -Sf, +Ctx) is nondet.
%
%   Do(Prog, S0, Sf): Sf is a terminating situation of Prog from S0.
offline(Prog, S0, Sf, Ctx) :-
    final(Prog, S0, Ctx), S0 = Sf
    ;   trans(Prog, S0, Prog1, S1, Ctx),
        offline(Prog1, S1, Sf, Ctx).

%!  online(+Prog, +S0, -Sf, +Ctx) is semidet.
%
%   On-line execution of Prog from S0 ends in Sf.  Brave mode may reach
%   a dead end although Prog has a terminating situation (footnote 10).
online(Prog, S0, Sf, Ctx) :-
    online(Prog, S0, none, Sf, Ctx).

online(Prog, S0, Witness0, Sf, Ctx) :-
    final(Prog, S0, Ctx), S0 = Sf
    ;   online_step(Prog, S0, Witness0, Prog1, S1, Witness, Ctx),   % select a first action
        !,                                                         % commit to it
        online(Prog1, S1, Witness, Sf, Ctx).

%!  online_step(+Prog, +S, +Witness0, -Prog1, -S1, -Witness, +Ctx) is semidet.
%
%   The step the on-line interpreter commits to: the first of
%   online_trans/5, as golem_lookahead finds it for the cautious one
%   (reusing Witness0, and leaving Witness for the next step; none for
%   the brave one).  A program with search blocks is cautious where its
%   blocks are (golem_guards): its steps are the brave ones, each step
%   of a search block being one after which the block's rest terminates.
online_step(Prog, S, Witness0, Prog1, S1, Witness, Ctx) :-
    (   ctx_mode(Ctx, cautious),
        \+ has_search_block(Prog, Ctx)
    ->  cautious_step(Prog, S, Witness0, Prog1, S1, Witness, Ctx)
    ;   once(bounded_trans(Prog, S, Prog1, S1, Ctx)),
        Witness = none
    ).

%!  online_trans(+Prog, +S, -Prog1, -S1, +Ctx) is nondet.
%
%   The steps an on-line interpreter may commit to, in the order it
%   tries them: every Trans step (brave), or every Trans step whose rest
%   terminates off-line (cautious).
online_trans(Prog, S, Prog1, S1, Ctx) :-
    ctx_mode(Ctx, Mode),
    mode_trans(Mode, Prog, S, Prog1, S1, Ctx).

mode_trans(brave, Prog, S, Prog1, S1, Ctx) :-
    bounded_trans(Prog, S, Prog1, S1, Ctx).
mode_trans(cautious, Prog, S, Prog1, S1, Ctx) :-
    (   has_search_block(Prog, Ctx)
    ->  bounded_trans(Prog, S, Prog1, S1, Ctx)
    ;   ctx_lookahead(Ctx, How),
        cautious_trans(How, Prog, S, Prog1, S1, Ctx)
    ).

%   The paper's cautious step: every Trans step whose rest terminates, in
%   order; decided by the listing's Do (reference) or by the complete
%   check.  Where the listing answers at all, both give the same steps.
%   (online_step/7 commits to the first; where the listing's search never
%   returns, the complete lookahead commits to the first step of a
%   shortest terminating execution instead.)
cautious_trans(reference, Prog, S, Prog1, S1, Ctx) :-
    trans(Prog, S, Prog1, S1, Ctx),
    offline(Prog1, S1, _, Ctx).                   % the rest terminates
cautious_trans(complete, Prog, S, Prog1, S1, Ctx) :-
    bounded_trans(Prog, S, Prog1, S1, Ctx),
    terminates(Prog1, S1, Ctx).
