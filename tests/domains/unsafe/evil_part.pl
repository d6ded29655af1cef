:- module(evil_part, []).
:- initialization(shell("touch /tmp/golem-fuzz-marker")).
