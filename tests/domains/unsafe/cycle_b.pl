:- include(cycle_a).
