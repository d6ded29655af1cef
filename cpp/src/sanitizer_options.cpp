// Built into every executable of the build that links golem, only with
// -DGOLEM_SANITIZE=address or thread: the defaults golem needs under the
// sanitizers, so that tests, the CLI and the examples need no environment
// variables.
extern "C" {

#ifdef GOLEM_TSAN_SUPPRESSIONS
// Races inside libswipl, which is not instrumented (the file says which).
// ThreadSanitizer also sleeps a second at every exit by default
// (atexit_sleep_ms=1000, for threads still running to show races): a CLI
// test's every process, and tests/exit_time_test.py, which reads a wait
// at exit as golem's.  golem's threads are joined, or blocked in
// sigwait(), by then.
const char* __tsan_default_options() { return "suppressions=" GOLEM_TSAN_SUPPRESSIONS ":atexit_sleep_ms=0"; }
#endif

// Threads that attach a Prolog engine need use_sigaltstack=0.
const char* __asan_default_options() { return "use_sigaltstack=0:detect_leaks=1"; }

const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

// golem never calls PL_cleanup() (anything still alive when it runs would
// crash), so SWI-Prolog's own allocations, and those of the GMP library it
// keeps big integers in, are still there at exit; they are not golem's.
const char* __lsan_default_suppressions() { return "leak:libswipl.so\nleak:libgmp.so\n"; }

// Without this, a process with suppressed leaks prints a table of them on
// stderr at exit, which tests that expect nothing on stderr would read.
const char* __lsan_default_options() { return "print_suppressions=0"; }
}
