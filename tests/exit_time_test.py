#!/usr/bin/env python3
"""No golem command waits at its end (issue 13): a run's wall time is its
CPU time (all its threads, user and system) plus a small constant.

    python3 tests/exit_time_test.py build/bin/golem

The signal watcher once polled ten times a second and each run waited for
its last poll at exit, between 0 and 100 ms.  Scheduling adds little to a
run's wall time, but a loaded machine can delay any one run; so each
command runs several times, and its median gap (wall time less CPU time)
is what must be small.  CTest runs this test alone (RUN_SERIAL).  This is
not a speed target (those are golem-bench's): a gap is time the process
spent neither running nor waited for by anything but itself.
"""
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
GOLEM = os.path.abspath(sys.argv[1])
RUNS = 9
MOST_GAP_MS = 25.0  # the median of the old watcher's wait was about 50 ms

COMMANDS = {
    "run of the 5.2 trace": ["run", "domains/blocks/blocks.pl", "--exo", "domains/blocks/paper-5.2.exo"],
    "check": ["check", "domains/blocks/blocks.pl"],
    "serve, its input closed at once": ["serve"],
}


def gap_ms(arguments):
    """Wall time less CPU time of one run, in ms; the run must succeed."""
    start = time.monotonic()
    process = subprocess.Popen([GOLEM] + arguments, cwd=ROOT, stdin=subprocess.DEVNULL,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(process.pid, 0)
    wall = time.monotonic() - start
    if not os.WIFEXITED(status) or os.WEXITSTATUS(status) != 0:
        raise SystemExit("FAILED: golem %s ended with status %d" % (" ".join(arguments), status))
    return (wall - usage.ru_utime - usage.ru_stime) * 1e3


failures = []
for name, arguments in COMMANDS.items():
    gaps = [gap_ms(arguments) for _ in range(RUNS)]
    median = statistics.median(gaps)
    print("%s: median gap %.1f ms (runs: %s)" % (name, median, ", ".join("%.1f" % g for g in gaps)))
    if median >= MOST_GAP_MS:
        failures.append(name)
        print("FAILED: %s waits %.1f ms beyond its CPU time (at most %.0f)" % (name, median, MOST_GAP_MS))

sys.exit(1 if failures else 0)
