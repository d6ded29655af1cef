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
            online_trans/5            % +Prog, +S, -Prog1, -S1, +Ctx
          ]).

:- use_module(context).
:- use_module(evaluator).
:- use_module(transitions).
:- use_module(lookahead, [cautious_step/7]).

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
    final(Prog, S0, Ctx), S0 = Sf
    ;   online_trans(Prog, S0, Prog1, S1, Ctx),   % select a first action
        !,                                        % commit to it
        online(Prog1, S1, Sf, Ctx).

%!  online_trans(+Prog, +S, -Prog1, -S1, +Ctx) is nondet.
%
%   The steps an on-line interpreter may commit to, in the order it
%   tries them: every Trans step (brave), or every Trans step whose rest
%   terminates off-line (cautious).
online_trans(Prog, S, Prog1, S1, Ctx) :-
    ctx_mode(Ctx, Mode),
    mode_trans(Mode, Prog, S, Prog1, S1, Ctx).

mode_trans(brave, Prog, S, Prog1, S1, Ctx) :-
    trans(Prog, S, Prog1, S1, Ctx).
mode_trans(cautious, Prog, S, Prog1, S1, Ctx) :-
    ctx_lookahead(Ctx, How),
    cautious_trans(How, Prog, S, Prog1, S1, Ctx).

%   The paper's cautious step: every Trans step whose rest terminates, in
%   order.  The complete one commits to the same first step when the
%   listing finds it within the inference budget; when it does not (a
%   depth-first search that never returns), to the first step of the
%   shortest terminating execution.
cautious_trans(reference, Prog, S, Prog1, S1, Ctx) :-
    trans(Prog, S, Prog1, S1, Ctx),
    offline(Prog1, S1, _, Ctx).                   % the rest terminates
cautious_trans(complete, Prog, S, Prog1, S1, Ctx) :-
    cautious_step(Prog, S, none, Prog1, S1, _, Ctx).
