/*  golem_ground_memo: answers of pure predicates on ground terms, kept.

    Not in the paper.  Some of golem's own walks over programs run again
    and again on the same terms: Trans and Final of pi(V, P) substitute V
    through the whole of P (footnote 3's delta^v_x) at every step of
    every search that reaches it, and the monitor asks at every step
    whether the remaining program has a search block.  Their answers
    depend on the ground term they walk alone (and on the construct
    table, which the callers put in the key), so each is worked out once
    per term and thread and then copied out, as a clause is: a variable
    of an answer is a fresh one at each use.

    The table is thread-local (no thread waits for another's) and holds
    at most max_kept_cells/1 cells of terms; past that it starts again
    empty.  It is a cache, never a source of answers of its own: with it
    emptied at any point, every answer is the same.
*/
:- module(golem_ground_memo,
          [ memo_answer/4,            % +Table, +Key, ?Answer, :Goal
            forget_memo_answers/0,
            kept_memo_cells/1         % -Cells
          ]).

:- use_module(library(terms), [term_size/2]).   % in the saved state, not autoloaded at a run's first use

:- meta_predicate memo_answer(+, +, ?, 0).

:- thread_local kept_answer/4.          % Hash, Table, Key, yes(Answer) or no

%   The cells (term_size/2) of the answers and keys a thread keeps, at
%   most: a long run meets ever new remaining programs, and the old ones
%   are seldom met again.  About 16 MiB of terms.
max_kept_cells(2_000_000).

%!  memo_answer(+Table, +Key, ?Answer, :Goal) is semidet.
%
%   Goal is semidet, binds Answer and nothing else, and how it ends
%   depends on the term Key alone (Table names what Goal computes).
%   Succeeds with Answer as Goal would; for a ground Key, Goal runs only
%   the first time a thread asks for Key in Table (a Key that is not
%   ground is not kept).  An exception of Goal is raised and nothing is
%   kept.
memo_answer(Table, Key, Answer, Goal) :-
    term_hash(Key, Hash),
    (   var(Hash)                       % not ground: nothing to key on
    ->  call(Goal)
    ;   kept_answer(Hash, Table, Key, Kept)
    ->  Kept = yes(Answer)
    ;   (   call(Goal)
        ->  Outcome = yes(Answer)
        ;   Outcome = no
        ),
        keep(Hash, Table, Key, Outcome),
        Outcome = yes(Answer)
    ).

keep(Hash, Table, Key, Outcome) :-
    term_size(Key-Outcome, Cells),
    kept_cells(Kept0),
    max_kept_cells(Most),
    (   Kept0 + Cells > Most
    ->  forget_memo_answers,
        Kept = Cells
    ;   Kept is Kept0 + Cells
    ),
    nb_setval(golem_ground_memo_cells, Kept),
    assertz(kept_answer(Hash, Table, Key, Outcome)).

%!  kept_memo_cells(-Cells) is det.
%
%   The cells the calling thread's table holds.
kept_memo_cells(Cells) :-
    kept_cells(Cells).

kept_cells(Cells) :-
    (   nb_current(golem_ground_memo_cells, Cells)
    ->  true
    ;   Cells = 0
    ).

%!  forget_memo_answers is det.
%
%   Empties the calling thread's table.
forget_memo_answers :-
    retractall(kept_answer(_, _, _, _)),
    nb_setval(golem_ground_memo_cells, 0).
