/*  golem_declarations: the predicates by which a domain file declares
    itself to golem (Sections 2 and 5.1).

    One row per declaration: the paper's axioms (primitive actions, Poss),
    golem's own (fluent and defined-fluent declarations, procedures, a
    default program, the undo axioms of a recovery by undoing, and how the
    run report draws the world).  The rest of golem reads this table
    rather than listing declarations again: which must be present,
    which are declared empty when left out, which are not the domain's
    own predicates to a condition, and which hold no situations.
*/
:- module(golem_declarations,
          [ declaration/3,            % ?Name/?Arity, ?Need, ?Situations
            declaration/2,            % ?Name, ?Arity
            check_inferences/1        % -Limit
          ]).

%!  declaration(?Indicator, ?Need, ?Situations) is nondet.
%
%   Name/Arity is a declaration; Need is required or optional (an
%   optional one left out is declared empty); Situations is yes when its
%   clauses take situations as arguments, no when they hold actions,
%   programs or patterns only.
declaration(primitive_action/1, required, no).
declaration(exogenous_action/1, optional, no).
declaration(poss/2, required, yes).
declaration(fluent/1, optional, no).
declaration(defined_fluent/1, optional, no).
declaration(proc/2, optional, no).
declaration(default_program/1, optional, no).
declaration(undo/3, optional, yes).
declaration(drawing/1, optional, no).

%!  declaration(?Name, ?Arity) is nondet.
declaration(Name, Arity) :-
    declaration(Name/Arity, _, _).

%!  check_inferences(-Limit) is det.
%
%   The inference budget of one call of a domain's declaration while it
%   is checked (at load, and for the actions a program names).
check_inferences(10000000).
