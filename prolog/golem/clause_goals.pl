/*  golem_clause_goals: the goals a clause body calls.

    The checks made when a domain loads (golem_domain: every goal is
    defined; golem_situation_patterns: no goal compares situations) look
    at each goal a clause body calls, through Prolog's control constructs
    and the common meta-calls.  Goals qualified by another module are
    that module's business and are not looked into.  golem_symmetry asks
    of every goal, qualified ones too, whether it reads names.
*/
:- module(golem_clause_goals,
          [ called_goal/2,            % +Body, -Goal
            body_goal/2               % +Body, -Goal
          ]).

%!  called_goal(+Body, -Goal) is nondet.
%
%   Goal is a goal Body calls, left to right, other than one qualified by
%   another module.
called_goal(Body, Goal) :-
    body_goal(Body, Goal),
    Goal \= _:_.

%!  body_goal(+Body, -Goal) is nondet.
%
%   Goal is a goal Body calls, left to right, a qualified goal M:G as it
%   stands (not looked into).
body_goal(G, _) :- var(G), !, fail.
body_goal((A, B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal((A ; B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal((A -> B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal((A *-> B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal(\+ A, G) :- !, body_goal(A, G).
body_goal(not(A), G) :- !, body_goal(A, G).
body_goal(once(A), G) :- !, body_goal(A, G).
body_goal(ignore(A), G) :- !, body_goal(A, G).
body_goal(forall(A, B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal(findall(_, A, _), G) :- !, body_goal(A, G).
body_goal(findall(_, A, _, _), G) :- !, body_goal(A, G).
body_goal(aggregate_all(_, A, _), G) :- !, body_goal(A, G).
body_goal(G, G) :- callable(G).
