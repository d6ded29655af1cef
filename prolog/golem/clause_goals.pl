/*  golem_clause_goals: the goals a clause body calls.

    The checks made when a domain loads (golem_domain: every goal is
    defined; golem_situation_patterns: no goal compares situations) look
    at each goal a clause body calls, through Prolog's control constructs
    and the common meta-calls.  Goals qualified by another module are
    that module's business and are not looked into.
*/
:- module(golem_clause_goals,
          [ called_goal/2             % +Body, -Goal
          ]).

%!  called_goal(+Body, -Goal) is nondet.
%
%   Goal is a goal Body calls, left to right.
called_goal(G, _) :- var(G), !, fail.
called_goal((A, B), G) :- !, ( called_goal(A, G) ; called_goal(B, G) ).
called_goal((A ; B), G) :- !, ( called_goal(A, G) ; called_goal(B, G) ).
called_goal((A -> B), G) :- !, ( called_goal(A, G) ; called_goal(B, G) ).
called_goal((A *-> B), G) :- !, ( called_goal(A, G) ; called_goal(B, G) ).
called_goal(\+ A, G) :- !, called_goal(A, G).
called_goal(not(A), G) :- !, called_goal(A, G).
called_goal(once(A), G) :- !, called_goal(A, G).
called_goal(ignore(A), G) :- !, called_goal(A, G).
called_goal(forall(A, B), G) :- !, ( called_goal(A, G) ; called_goal(B, G) ).
called_goal(findall(_, A, _), G) :- !, called_goal(A, G).
called_goal(findall(_, A, _, _), G) :- !, called_goal(A, G).
called_goal(aggregate_all(_, A, _), G) :- !, called_goal(A, G).
called_goal(_:_, _) :- !, fail.                 % another module's business
called_goal(G, G) :- callable(G).
