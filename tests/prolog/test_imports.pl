/*  Every library predicate golem's modules call is imported, not left to
    the autoloader.  golem starts from a saved state of its compiled
    modules (docs/design.md, Start-up); a call resolved only when it is
    first made loads the library from source at every start (SWI-Prolog's
    library index, then the library itself), after the state.

        swipl -g run_tests -t halt tests/prolog/test_imports.pl

    The modules are loaded here with autoloading limited to explicit
    autoload/2 declarations (those of SWI-Prolog's own libraries), so a
    call that would have been autoloaded is left undefined, and the code
    walk lists it.  golem_native_* predicates are foreign, registered by
    the C++ library, and undefined in plain swipl.  Module user imports
    nothing else here (plunit's names aside): golem's modules would see
    it.
*/
:- set_prolog_flag(autoload, explicit).
:- use_module(library(plunit)).
:- use_module(library(prolog_codewalk), []).
:- use_module('../../prolog/golem/embedding').

:- dynamic undefined_call/2.

%!  note_undefined(+Callee, +Caller, +Location) is det.
note_undefined(Module:Goal, _Caller, Location) :-
    functor(Goal, Name, Arity),
    golem_module(Module),
    \+ sub_atom(Name, 0, _, _, golem_native_),
    !,
    assertz(undefined_call(Module:Name/Arity, Location)).
note_undefined(_, _, _).

%!  undefined_calls(-Predicates) is det.
%
%   The predicates golem's modules call that nothing defines or imports.
undefined_calls(Predicates) :-
    retractall(undefined_call(_, _)),
    prolog_codewalk:prolog_walk_code([undefined(trace), on_trace(user:note_undefined), source(false)]),
    findall(Predicate, undefined_call(Predicate, _), Predicates0),
    sort(Predicates0, Predicates).

golem_module(Module) :-
    module_property(Module, file(File)),
    sub_atom(File, _, _, _, '/prolog/golem/').

:- begin_tests(imports).

test(golem_calls_no_predicate_it_does_not_import, Undefined == []) :-
    undefined_calls(Undefined).

:- end_tests(imports).
