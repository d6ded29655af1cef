#!/usr/bin/env python3
"""No golem command waits at its end (issue 13): a run's wall time is its
CPU time (all its threads, user and system) plus a small constant.

    python3 tests/exit_time_test.py build/bin/golem [swipl]

The signal watcher once polled ten times a second and each run waited for
its last poll at exit, between 0 and 100 ms.  Scheduling adds little to a
run's wall time, but a loaded machine can delay any one run; so each
command runs several times, alternately with `swipl -q -g halt` (a process
that waits for nothing), and its median gap (wall time less CPU time, less
the wait for the CPU that swipl's runs show per ms of CPU) must be a small
constant.  CTest runs this
test alone (RUN_SERIAL).  This is not a speed target (those are
golem-bench's): a gap is time the process spent neither running nor
waiting for the CPU.
"""
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
GOLEM = os.path.abspath(sys.argv[1])
RUNS = 11
MOST_EXCESS_MS = 25.0  # the median of the old watcher's wait was about 50 ms
SWIPL = sys.argv[2] if len(sys.argv) > 2 else "swipl"

COMMANDS = {
    "run of the 5.2 trace": ["run", "domains/blocks/blocks.pl", "--exo", "domains/blocks/paper-5.2.exo"],
    "check": ["check", "domains/blocks/blocks.pl"],
    "serve, its input closed at once": ["serve"],
}


def gap_and_cpu_ms(argv):
    """Wall time less CPU time of one run, and its CPU time, in ms; the
    run must succeed."""
    start = time.monotonic()
    process = subprocess.Popen(argv, cwd=ROOT, stdin=subprocess.DEVNULL,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(process.pid, 0)
    wall = time.monotonic() - start
    if not os.WIFEXITED(status) or os.WEXITSTATUS(status) != 0:
        raise SystemExit("FAILED: %s ended with status %d" % (" ".join(argv), status))
    cpu = usage.ru_utime + usage.ru_stime
    return (wall - cpu) * 1e3, cpu * 1e3


failures = []
for name, arguments in COMMANDS.items():
    runs, baseline = [], []
    for _ in range(RUNS):
        runs.append(gap_and_cpu_ms([GOLEM] + arguments))
        baseline.append(gap_and_cpu_ms([SWIPL, "-q", "-g", "halt"]))
    # A loaded machine makes a process wait for the CPU in proportion to
    # the CPU it needs: swipl's runs say how much per ms of CPU.
    waiting = statistics.median(gap / cpu for gap, cpu in baseline)
    excess = statistics.median(gap - waiting * cpu for gap, cpu in runs)
    print("%s: median gap %.1f ms beyond the %.2f ms per ms of CPU swipl waited (runs: %s)" %
          (name, excess, waiting, ", ".join("%.1f/%.1f" % run for run in runs)))
    if excess >= MOST_EXCESS_MS:
        failures.append(name)
        print("FAILED: %s waits %.1f ms beyond its CPU time (at most %.0f)" % (name, excess, MOST_EXCESS_MS))

sys.exit(1 if failures else 0)
