/*  golem_input_limits: how much of any text golem reads as terms.

    Not in the paper: the bounds that keep untrusted input (programs,
    exogenous reports, domain files) from overflowing the C stack.
    SWI-Prolog's reader descends into brackets and its writer into
    arguments by C recursion, which golem, embedded with --no-signals,
    cannot catch (docs/robustness.md, "Limits").  So text is scanned for
    its bracket nesting before it is read, a term read is refused when it
    is nested too deep, and terms are written with a depth bound.
*/
:- module(golem_input_limits,
          [ max_bracket_nesting/1,     % -Limit
            max_term_depth/1,          % -Limit
            text_nesting_problem/2,    % +Text, -Problem
            text_nesting_line/2,       % +Text, -Line
            term_depth_problem/2,      % +Term, -Problem
            bounded_writeq/2           % +Term, -String
          ]).

%!  max_bracket_nesting(-Limit) is det.
%
%   The deepest nesting of (), [] and {} a text may have: far beyond any
%   program or domain written by hand, far below what overflows the
%   reader's C recursion (about 15,000 on an 8 MiB stack).
max_bracket_nesting(1000).

%!  max_term_depth(-Limit) is det.
%
%   The deepest term (list tails do not count) read from input, and how
%   deep the writer descends before it writes "...".
max_term_depth(10000).

%!  text_nesting_problem(+Text, -Problem) is semidet.
%
%   Problem says where Text (a string or code list) nests its brackets
%   deeper than max_bracket_nesting/1; fails when it does not.  Brackets
%   in quoted text, character codes (0'c) and comments do not count.
text_nesting_problem(Text, Problem) :-
    text_nesting_line(Text, Line),
    max_bracket_nesting(Limit),
    format(string(Problem), "brackets nested deeper than ~d levels (line ~d of the text)", [Limit, Line]).

%!  text_nesting_line(+Text, -Line) is semidet.
%
%   Line is the first line of Text (a string or code list) where its
%   brackets nest deeper than max_bracket_nesting/1.
text_nesting_line(Text, Line) :-
    (   string(Text) -> string_codes(Text, Codes) ; Codes = Text ),
    max_bracket_nesting(Limit),
    scan_normal(Codes, 0, 0' , 1, Limit, Line).

%   scan_normal(+Codes, +Depth, +Previous, +Line, +Limit, -ProblemLine):
%   succeeds with the line where the nesting first exceeds Limit.
scan_normal([C|Cs], Depth, Previous, Line, Limit, Problem) :-
    (   opening(C)
    ->  Depth1 is Depth + 1,
        (   Depth1 > Limit
        ->  Problem = Line
        ;   scan_normal(Cs, Depth1, C, Line, Limit, Problem)
        )
    ;   closing(C)
    ->  Depth1 is max(0, Depth - 1),
        scan_normal(Cs, Depth1, C, Line, Limit, Problem)
    ;   C == 0'\n
    ->  Line1 is Line + 1,
        scan_normal(Cs, Depth, C, Line1, Limit, Problem)
    ;   C == 0'%
    ->  scan_line_comment(Cs, Depth, Line, Limit, Problem)
    ;   C == 0'/, Cs = [0'*|Rest], \+ symbol_char(Previous)
    ->  scan_block_comment(Rest, Depth, Line, Limit, Problem)
    ;   C == 0'', Previous == 0'0
    ->  scan_character_code(Cs, Depth, Line, Limit, Problem)
    ;   C == 0'', code_type(Previous, digit)
    ->  scan_normal(Cs, Depth, 0'a, Line, Limit, Problem)   % radix notation, 16'FF
    ;   quote(C)
    ->  scan_quoted(Cs, C, Depth, Line, Limit, Problem)
    ;   scan_normal(Cs, Depth, C, Line, Limit, Problem)
    ).

%   0'c, 0'\n, 0'' and 0''' are character codes, not quoted text.
scan_character_code([0'\\, _|Cs], Depth, Line, Limit, Problem) :- !,
    scan_normal(Cs, Depth, 0'a, Line, Limit, Problem).
scan_character_code([0'', 0''|Cs], Depth, Line, Limit, Problem) :- !,
    scan_normal(Cs, Depth, 0'a, Line, Limit, Problem).
scan_character_code([C|Cs], Depth, Line, Limit, Problem) :- !,
    line_after(C, Line, Line1),
    scan_normal(Cs, Depth, 0'a, Line1, Limit, Problem).

scan_quoted([C|Cs], Quote, Depth, Line, Limit, Problem) :-
    line_after(C, Line, Line1),
    (   C == Quote
    ->  scan_normal(Cs, Depth, 0'a, Line1, Limit, Problem)
    ;   C == 0'\\, Cs = [Escaped|Rest]
    ->  line_after(Escaped, Line1, Line2),
        scan_quoted(Rest, Quote, Depth, Line2, Limit, Problem)
    ;   scan_quoted(Cs, Quote, Depth, Line1, Limit, Problem)
    ).

scan_line_comment([C|Cs], Depth, Line, Limit, Problem) :-
    (   C == 0'\n
    ->  Line1 is Line + 1,
        scan_normal(Cs, Depth, C, Line1, Limit, Problem)
    ;   scan_line_comment(Cs, Depth, Line, Limit, Problem)
    ).

scan_block_comment([C|Cs], Depth, Line, Limit, Problem) :-
    (   C == 0'*, Cs = [0'/|Rest]
    ->  scan_normal(Rest, Depth, 0' , Line, Limit, Problem)
    ;   line_after(C, Line, Line1),
        scan_block_comment(Cs, Depth, Line1, Limit, Problem)
    ).

line_after(C, Line, Line1) :-
    (   C == 0'\n -> Line1 is Line + 1 ; Line1 = Line ).

opening(0'().
opening(0'[).
opening(0'{).
closing(0')).
closing(0']).
closing(0'}).
quote(0'').
quote(0'").
quote(0'`).

%   A comment opening /* right after a symbol character may be part of
%   a symbol atom (-/*): counting on as if it were not a comment can only
%   overestimate the nesting.
symbol_char(C) :-
    memberchk(C, `#$&*+-./:<=>?@^~\\`).

%!  term_depth_problem(+Term, -Problem) is semidet.
%
%   Problem says that Term is nested deeper than max_term_depth/1 (the
%   tail of a list does not count as nesting); fails when it is not.
term_depth_problem(Term, Problem) :-
    max_term_depth(Limit),
    \+ within_depth(Term, Limit),
    format(string(Problem), "a term nested deeper than ~d levels", [Limit]).

within_depth(Term, Depth) :-
    (   compound(Term)
    ->  Depth > 0,
        Depth1 is Depth - 1,
        (   Term = [Head|Tail]
        ->  within_depth(Head, Depth1),
            within_depth_tail(Tail, Depth)
        ;   functor(Term, _, Arity),
            within_depth_arguments(1, Arity, Term, Depth1)
        )
    ;   true
    ).

within_depth_tail(Tail, Depth) :-
    (   nonvar(Tail), Tail = [Head|Rest]
    ->  Depth1 is Depth - 1,
        within_depth(Head, Depth1),
        within_depth_tail(Rest, Depth)
    ;   within_depth(Tail, Depth)
    ).

within_depth_arguments(I, Arity, Term, Depth) :-
    (   I > Arity
    ->  true
    ;   arg(I, Term, Argument),
        within_depth(Argument, Depth),
        I1 is I + 1,
        within_depth_arguments(I1, Arity, Term, Depth)
    ).

%!  bounded_writeq(+Term, -String) is det.
%
%   String is Term as writeq/1 writes it, except that below
%   max_term_depth/1 levels (or past as many list elements) it writes
%   "...": a term built at run time may be deeper than any input.
bounded_writeq(Term, String) :-
    max_term_depth(Limit),
    format(string(String), "~W", [Term, [quoted(true), numbervars(true), max_depth(Limit)]]).
