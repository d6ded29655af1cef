/*  Unit tests of golem_input_limits: the bracket scan that runs before
    SWI-Prolog's reader, the depth of terms read, and bounded writing, in
    plain swipl (no term is read, so none of the reader's own limits is
    met here):

        swipl -g run_tests -t halt tests/prolog/test_input_limits.pl
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/golem/input_limits').

repeated(Part, Times, Text) :-
    length(Parts, Times),
    maplist(=(Part), Parts),
    atomics_to_string(Parts, Text).

nested(Open, Close, Depth, Text) :-
    repeated(Open, Depth, Opening),
    repeated(Close, Depth, Closing),
    atomics_to_string([Opening, a, Closing], Text).

:- begin_tests(bracket_scan).

test(each_bracket_nests, [forall(member(Open-Close, ["("-")", "["-"]", "{"-"}", "f("-")"]))]) :-
    nested(Open, Close, 1001, Deep),
    assertion(text_nesting_line(Deep, 1)),
    nested(Open, Close, 1000, Within),
    assertion(\+ text_nesting_line(Within, _)).

test(the_line_is_the_first_too_deep) :-
    nested("(", ")", 1001, Deep),
    atomics_to_string(["a.\n", "b.\n% comment\n", Deep], Text),
    text_nesting_line(Text, Line),
    assertion(Line == 4).

test(brackets_in_quotes_do_not_count, [forall(member(Quote, ["'", "\"", "`"]))]) :-
    repeated("(", 2000, Inside),
    atomics_to_string(["f(", Quote, Inside, Quote, ")"], Text),
    assertion(\+ text_nesting_line(Text, _)).

test(an_escaped_quote_does_not_end_the_quote) :-
    repeated("(", 2000, Inside),
    atomics_to_string(["f('\\'", Inside, "')"], Text),
    assertion(\+ text_nesting_line(Text, _)).

test(character_codes_do_not_count) :-
    repeated("0'(, ", 2000, Codes),
    atomics_to_string(["[", Codes, "0'a, 0''', 0'', 0'\\n]"], Text),
    assertion(\+ text_nesting_line(Text, _)).

test(comments_do_not_count) :-
    repeated("(", 2000, Brackets),
    atomics_to_string(["a /* ", Brackets, " */ b % ", Brackets, "\nc"], Text),
    assertion(\+ text_nesting_line(Text, _)).

% "-/*" may be a symbol atom, not a comment: counting on can only refuse
% more, never let deep nesting through.
test(a_comment_after_a_symbol_character_is_counted) :-
    nested("(", ")", 1001, Deep),
    atomics_to_string(["x -/* ", Deep], Text),
    assertion(text_nesting_line(Text, 1)).

test(radix_numbers_are_not_quotes) :-
    nested("(", ")", 1001, Deep),
    atomics_to_string(["16'FF, ", Deep, " '"], Text),
    assertion(text_nesting_line(Text, 1)).

:- end_tests(bracket_scan).

:- begin_tests(term_depth).

chain(0, z) :- !.
chain(N, f(T)) :- M is N - 1, chain(M, T).

test(deep_terms_are_found) :-
    chain(10001, Deep),
    assertion(term_depth_problem(Deep, _)),
    chain(9999, Within),
    assertion(\+ term_depth_problem(Within, _)).

test(list_tails_do_not_nest) :-
    numlist(1, 100000, Long),
    assertion(\+ term_depth_problem(Long, _)).

test(writing_is_bounded) :-
    chain(100000, Deep),
    bounded_writeq(Deep, Text),
    assertion(sub_string(Text, _, _, _, "...")),
    bounded_writeq(f('A b', "s", [1, 2]), Plain),
    assertion(Plain == "f('A b',\"s\",[1,2])").

:- end_tests(term_depth).
