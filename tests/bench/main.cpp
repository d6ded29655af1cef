// golem-bench: the native fluent evaluator against the paper's regression,
// side by side in one run (issue 4's benchmarks).  Prints medians and the
// machine they ran on; asserts nothing.
//
//   golem-bench [--smoke] [--only paper|queries|long|recovery|planner|congolog|verify]
//   (--smoke: tiny sizes, to check it runs; its numbers mean nothing)
//
// 1. The Section 5.2 trace in-process (Prolog already started), and as a
//    whole process (golem run, from the compiled state and compiling the
//    sources) against swipl -q -g halt, alternately in one run.
// 2. One fluent query at situation length 10, 100, 1,000, 10,000: the
//    ground query clear(r1) and the enumeration of every on(X, Y).
// 3. A long monitored run: rounds of "build rome, put everything back"
//    (tests/bench/cycles.pl) from one situation to the next, cautious,
//    against a seeded adversary, for 10,000 steps: the step latency at the
//    start and at the end, and memory.
// 4. Recovery from a disturbance needing k = 1..5 actions, with N = 14, 30
//    and 60 blocks: the fast search against the paper's listing, each
//    row's searches in a process of their own (--recovery-row).
// 5. The book-style planner (domains/planner/planner.pl, bfs(9): nine
//    moves, ten blocks): a cautious run without disturbances against one
//    off-line Do of the same program, in the same process.
// 6. ConGolog (issue 14): the cautious lookahead over the interleavings of
//    conc of two straight-line branches of six actions (924 interleavings),
//    stuck detection on three branches that cannot all finish
//    (tests/bench/interleavings.pl), and the coffee robot's prioritized
//    interrupts (a program that never ends) for 10,000 monitored steps
//    against a seeded adversary: step latency at the start and the end,
//    and memory.
// 7. golem verify (issue 15): strong correctness of the paper's program
//    over every single move or moveToTable at every monitor call before
//    the goal holds (--pre neg(goal)): one disturbance, then two, with 1
//    and 2 threads (configurations per second, speed-up), and the same
//    with 20 blocks (no symmetry reduction: docs/design.md, golem verify).
#include <SWI-Prolog.h>
#include <pthread.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "golem/golem.hpp"
#include "machine.hpp"
#include "prolog.hpp"

namespace {

using golem_bench::median;
using golem_bench::seconds;

using golem::detail::Call;
using golem::detail::Determinism;
using golem::detail::In;

constexpr const char* kBench = "golem_bench";  // tests/bench/bench.pl

void check(bool ok, const char* what) {
    if (!ok) {
        std::cerr << "golem-bench: " << what << " failed\n";
        std::exit(2);
    }
}

double seconds_of(term_t t) {
    double s = 0;
    check(PL_get_float(t, &s) != 0, "seconds");
    return s;
}

void load_helpers() { Call("use_module", {In::atom(GOLEM_BENCH_DIR "/bench.pl")}, 0, Determinism::Det, "user"); }

/// Median seconds per query over batches.
double query_time(term_t situation, const char* kind, long reps, int batches) {
    std::vector<double> per_query;
    for (int b = 0; b < batches; ++b) {
        const Call timed("bench_query", {In::atom(kind), In::ref(situation), In::integer(reps)}, 2, Determinism::Det,
                         kBench);
        per_query.push_back(seconds_of(timed.out(0)) / static_cast<double>(reps));
    }
    return median(per_query);
}

void queries(const golem::Domain& blocks, bool smoke) {
    std::cout << "\n2. One fluent query at situation length L (median of 5 batches, microseconds per query)\n"
              << std::setw(8) << "L" << std::setw(16) << "native ground" << std::setw(18) << "regression ground"
              << std::setw(9) << "ratio" << std::setw(16) << "native enum" << std::setw(18) << "regression enum"
              << std::setw(9) << "ratio" << '\n';
    const std::vector<long> lengths = smoke ? std::vector<long>{10, 100} : std::vector<long>{10, 100, 1000, 10000};
    for (long length : lengths) {
        const Call history("bench_history", {In::atom(blocks.module()), In::integer(7), In::integer(length)}, 1,
                           Determinism::Det, kBench);
        const Call native("bench_situation", {In::atom(blocks.module()), In::atom("native"), In::ref(history.out())}, 1,
                          Determinism::Det, kBench);
        const Call regression("bench_situation",
                              {In::atom(blocks.module()), In::atom("regression"), In::ref(history.out())}, 1,
                              Determinism::Det, kBench);
        // repetitions: about 0.05 s a batch on this kind of machine
        const long native_reps = smoke ? 100 : 20000;
        const long regression_reps = smoke ? 10 : std::max(1L, 2000000L / (length * length / 10 + 100));
        const double ng = query_time(native.out(), "ground", native_reps, 5);
        const double rg = query_time(regression.out(), "ground", regression_reps, 5);
        const double ne = query_time(native.out(), "enumerate", native_reps / 10, 5);
        const double re = query_time(regression.out(), "enumerate", std::max(1L, regression_reps / 10), 5);
        std::cout << std::fixed << std::setprecision(2) << std::setw(8) << length << std::setw(16) << ng * 1e6
                  << std::setw(18) << rg * 1e6 << std::setw(8) << std::setprecision(0) << rg / ng << "x"
                  << std::setprecision(2) << std::setw(16) << ne * 1e6 << std::setw(18) << re * 1e6 << std::setw(8)
                  << std::setprecision(0) << re / ne << "x" << '\n';
    }
}

extern "C" char** environ;

struct ProcessRun {
    double seconds = 0;  ///< wall clock
    long peak_kib = 0;   ///< the process's peak resident memory (when watched)
};

/// The process's peak resident memory so far (VmHWM), 0 once it is gone.
long peak_resident_kib(pid_t pid) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
    return 0;
}

/// Runs `argv` to its end, its output discarded; `compile_sources` sets
/// GOLEM_PROLOG_DIR, so that golem compiles its Prolog sources instead of
/// restoring its compiled state.  `ok_status` is the exit status expected.
/// With `watch_memory`, the peak is read every 10 ms while it runs (its
/// rusage would not do: a spawned child's ru_maxrss starts at its
/// parent's size, and this process grows past golem's).
/// With `small_pages`, the CLI does not ask for huge pages
/// (GOLEM_HUGE_PAGES=0; golem/heap.hpp).
ProcessRun run_process(std::vector<std::string> argv, bool compile_sources, int ok_status = 0,
                       bool watch_memory = false, bool small_pages = false) {
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e)
        if (std::strncmp(*e, "GOLEM_PROLOG_DIR=", 17) != 0 && std::strncmp(*e, "GOLEM_HUGE_PAGES=", 17) != 0)
            env.emplace_back(*e);
    if (compile_sources) env.emplace_back("GOLEM_PROLOG_DIR=" GOLEM_SOURCE_DIR "/prolog");
    if (small_pages) env.emplace_back("GOLEM_HUGE_PAGES=0");
    std::vector<char*> args, envp;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    pid_t pid = 0;
    int status = 0;
    ProcessRun run;
    run.seconds = seconds([&] {
        check(posix_spawn(&pid, args[0], &actions, nullptr, args.data(), envp.data()) == 0, "starting a process");
        if (!watch_memory) {
            waitpid(pid, &status, 0);
            return;
        }
        while (waitpid(pid, &status, WNOHANG) == 0) {
            run.peak_kib = std::max(run.peak_kib, peak_resident_kib(pid));
            usleep(10000);
        }
    });
    posix_spawn_file_actions_destroy(&actions);
    check(WIFEXITED(status) && WEXITSTATUS(status) == ok_status, "a whole-process run");
    return run;
}

double process_seconds(std::vector<std::string> argv, bool compile_sources, bool small_pages = false) {
    return run_process(std::move(argv), compile_sources, 0, false, small_pages).seconds;
}

void whole_process(bool smoke) {
    const int runs = smoke ? 1 : 21;
    const std::vector<std::string> run{GOLEM_CLI, "run", GOLEM_SOURCE_DIR "/domains/blocks/blocks.pl", "--exo",
                                       GOLEM_SOURCE_DIR "/domains/blocks/paper-5.2.exo"};
    const std::vector<std::string> check_only{GOLEM_CLI, "check", GOLEM_SOURCE_DIR "/domains/blocks/blocks.pl"};
    const std::vector<std::string> swipl{GOLEM_SWIPL, "-q", "-g", "halt"};
    std::vector<double> state, small, sources, checked, bare;
    for (int i = 0; i < runs; ++i) {  // alternately, so that a slow spell hits all alike
        state.push_back(process_seconds(run, false));
        small.push_back(process_seconds(run, false, true));
        sources.push_back(process_seconds(run, true));
        checked.push_back(process_seconds(check_only, false));
        bare.push_back(process_seconds(swipl, false));
    }
    const double st = median(state), sm = median(small), so = median(sources), ch = median(checked),
                 sw = median(bare);
    std::cout << "   whole process, wall clock (median of " << runs << ", alternately): golem run of the trace "
              << std::setprecision(1) << st * 1e3 << " ms from the compiled state (" << sm * 1e3
              << " ms with 4 KiB pages, GOLEM_HUGE_PAGES=0), " << so * 1e3
              << " ms compiling the sources; golem check " << ch * 1e3 << " ms; swipl -q -g halt " << sw * 1e3
              << " ms\n   golem run / swipl: " << std::setprecision(2) << st / sw << "x (4 KiB pages: " << sm / sw
              << "x; compiling the sources: " << so / sw << "x)\n";
}

double paper_trace_seconds(const golem::Domain& blocks, golem::Evaluator evaluator, bool listing_search) {
    golem::MonitorOptions options;
    options.evaluator = evaluator;
    if (listing_search) {
        options.recovery = golem::Recovery::Reference;
        options.lookahead = golem::Lookahead::Reference;
    }
    const auto program = golem::Program::parse(blocks, "tower : ?(goal)");
    const auto exo = golem::ScriptedExogenous::from_file(blocks, GOLEM_SOURCE_DIR "/domains/blocks/paper-5.2.exo");
    golem::Monitor monitor(program, options);
    monitor.set_exogenous_source(std::make_shared<golem::ScriptedExogenous>(exo));
    golem::Status status = golem::Status::Running;
    const double s = seconds([&] { status = monitor.run().status; });
    check(status == golem::Status::Completed, "the paper trace");
    return s;
}

void paper_trace(const golem::Domain& blocks, bool smoke) {
    const int runs = smoke ? 1 : 11;
    std::vector<double> fast, native, regression;
    for (int i = 0; i < runs; ++i) {
        fast.push_back(paper_trace_seconds(blocks, golem::Evaluator::Native, false));
        native.push_back(paper_trace_seconds(blocks, golem::Evaluator::Native, true));
        regression.push_back(paper_trace_seconds(blocks, golem::Evaluator::Regression, true));
    }
    const double f = median(fast), n = median(native), r = median(regression);
    std::cout << "\n1. The Section 5.2 trace in-process (median of " << runs << " runs)\n"
              << std::fixed << std::setprecision(2)
              << "   native evaluator, fast recovery and complete lookahead (the defaults): " << f * 1e3 << " ms\n"
              << "     (its first run, before earlier searches of the domain had left their action table and what\n"
              << "      its actions' preconditions and axioms answered for later ones: " << fast.front() * 1e3 << " ms)\n"
              << "   native evaluator, the listing's searches (--recovery/--lookahead reference): " << n * 1e3
              << " ms\n"
              << "   regression evaluator, the listing's searches (the paper's implementation): " << r * 1e3 << " ms\n"
              << std::setprecision(1) << "   evaluator: native " << r / n << "x faster than regression; search: fast "
              << n / f << "x faster than the listing's; together " << r / f << "x\n";
    whole_process(smoke);
}

/// Rounds of work from one situation to the next, for `steps` steps.
struct LongRun {
    std::vector<double> step_seconds;
    std::vector<std::pair<std::size_t, double>> rss;  // (step, MiB)
    std::size_t recoveries = 0;
    golem::Status status = golem::Status::Running;

    /// Records a step that took `s` seconds, and memory at step
    /// `first_mark` and every `every` steps.
    void record(const golem::StepResult& r, double s, std::size_t first_mark, std::size_t every) {
        if (!r.step) return;
        step_seconds.push_back(s);
        if (r.exogenous && r.exogenous->outcome == golem::ExogenousOutcome::Recovered) ++recoveries;
        const std::size_t n = step_seconds.size();
        if (n == first_mark || n % every == 0) rss.emplace_back(n, golem_bench::rss_mib());
    }
};

LongRun long_run(const golem::Domain& cycles, golem::Evaluator evaluator, std::size_t steps) {
    golem::MonitorOptions options;
    options.evaluator = evaluator;
    const auto round = golem::Program::parse(cycles, "round");
    golem::Monitor monitor(round, options);
    monitor.set_exogenous_source(std::make_shared<golem::RandomAdversary>(2026, 0.1, 2));
    LongRun result;
    while (result.step_seconds.size() < steps) {
        golem::StepResult r;
        const double s = seconds([&] { r = monitor.step(); });
        result.record(r, s, 10, 1000);
        if (r.status == golem::Status::Completed) {
            monitor.assign(round);  // the next round, from where the robot is
        } else if (r.status != golem::Status::Running) {
            result.status = r.status;
            break;
        }
    }
    return result;
}

double window_median(const std::vector<double>& v, std::size_t from, std::size_t to) {
    if (v.size() < to) return 0;
    return median(std::vector<double>(v.begin() + static_cast<long>(from), v.begin() + static_cast<long>(to)));
}

void long_runs(const golem::Domain& cycles, bool smoke) {
    const std::size_t native_steps = smoke ? 300 : 10000;
    const std::size_t regression_steps = smoke ? 100 : 500;
    std::cout << "\n3. Long monitored run: rounds of tests/bench/cycles.pl's round, cautious, adversary seed 2026\n"
              << "   (rate 0.1, up to 2 actions); step latency is the median over a window of 100 steps\n";
    const double rss_before = golem_bench::rss_mib();
    const LongRun native = long_run(cycles, golem::Evaluator::Native, native_steps);
    const auto store = golem::native_store_statistics(true);
    const double peak = golem_bench::peak_rss_mib();
    const std::size_t n = native.step_seconds.size();
    std::cout << std::fixed << std::setprecision(1) << "   native: " << n << " steps, " << native.recoveries
              << " recoveries; step 1-100 " << window_median(native.step_seconds, 0, 100) * 1e6 << " us, steps "
              << n - 99 << "-" << n << " " << window_median(native.step_seconds, n - 100, n) * 1e6
              << " us: end/start " << std::setprecision(2)
              << window_median(native.step_seconds, n - 100, n) / window_median(native.step_seconds, 0, 100) << "\n";
    std::cout << std::setprecision(1) << "   native memory: resident " << rss_before << " MiB before;";
    for (const auto& [step, mib] : native.rss) std::cout << " " << mib << " at step " << step << ";";
    std::cout << " peak " << peak << " MiB; store: " << store.live_nodes << " situations alive of "
              << store.created_nodes << " made, " << store.live_lists << " atom lists alive\n";

    const LongRun regression = long_run(cycles, golem::Evaluator::Regression, regression_steps);
    const std::size_t m = regression.step_seconds.size();
    std::cout << "   regression (only " << m << " steps: its steps grow with the history): step 1-100 "
              << window_median(regression.step_seconds, 0, 100) * 1e6 << " us, steps " << m - 99 << "-" << m << " "
              << window_median(regression.step_seconds, m - 100, m) * 1e6 << " us: end/start " << std::setprecision(2)
              << window_median(regression.step_seconds, m - 100, m) / window_median(regression.step_seconds, 0, 100)
              << "\n   at step " << m << ", native's step is " << std::setprecision(0)
              << window_median(regression.step_seconds, m - 100, m) /
                     window_median(native.step_seconds, m - 100, m)
              << "x faster than regression's\n";
}

/// The blocks world with `n` blocks: the paper's 14 and clear distractors
/// on the table, written next to the benchmark's other files.
golem::Domain blocks_with(std::size_t n) {
    std::ifstream in(GOLEM_SOURCE_DIR "/domains/blocks/blocks.pl");
    std::stringstream text;
    text << in.rdbuf();
    std::string domain = text.str();
    std::string extra;
    for (std::size_t i = 1; i + 14 <= n; ++i) extra += "block(d" + std::to_string(i) + ").\n";
    const std::string marker = "block(f).\n";
    domain.insert(domain.find(marker) + marker.size(), extra);
    const std::string file = std::string("/tmp/golem-bench-blocks-") + std::to_string(n) + ".pl";
    std::ofstream(file) << domain;
    return golem::Domain::load(file);
}

struct RecoveryTime {
    double seconds = 0;
    std::size_t situations = 0;  ///< situations the search made
    std::size_t unmade = 0;      ///< worlds it tested and failed without making their situations
    std::string plan;
};

RecoveryTime time_recovery(const golem::Domain& d, std::size_t k, const char* how) {
    static const char* tower[] = {"move(a1,o2)", "move(r1,a1)", "move(r2,r1)",
                                  "move(i1,r2)", "move(i2,i1)", "move(s1,i2)"};
    std::string disturbance = "[";
    for (std::size_t i = 0; i < k; ++i) disturbance += (i ? "," : "") + std::string(tower[i]);
    disturbance += "]";
    const auto before = golem::native_store_statistics(true);
    const Call timed("bench_recovery",
                     {In::atom(d.module()), In::text(disturbance), In::text("move(o2,m2) : pi(b3, ?(r(b3)) : move(b3, o2))"),
                      In::atom(how), In::integer(static_cast<long long>(std::max<std::size_t>(5, k)))},
                     2, Determinism::Det, kBench);
    RecoveryTime r;
    r.seconds = seconds_of(timed.out(0));
    r.plan = golem::detail::writeq(timed.out(1));
    const auto after = golem::native_store_statistics(false);
    r.situations = after.created_nodes - before.created_nodes;
    r.unmade = after.unmade_failures - before.unmade_failures;
    return r;
}

/// Peak memory of the whole golem run whose recovery is the table's 30
/// blocks, k = 5 row, with a plan and (--max-recovery 4) without one.
void recovery_memory() {
    blocks_with(30);  // writes /tmp/golem-bench-blocks-30.pl
    const std::string exo = "/tmp/golem-bench-tower-5.exo";
    std::ofstream(exo) << "move(a1,o2) : move(r1,a1) : move(r2,r1) : move(i1,r2) : move(i2,i1).\n";
    const auto run = [&](const char* bound, int status) {
        return run_process({GOLEM_CLI, "run", "/tmp/golem-bench-blocks-30.pl", "--program",
                            "?(true) : move(o2,m2) : pi(b3, ?(r(b3)) : move(b3, o2))", "--exo", exo,
                            "--max-recovery", bound, "--quiet"},
                           false, status, true);
    };
    const ProcessRun found = run("5", 0);
    const ProcessRun none = run("4", 1);  // unrecoverable: exit 1
    std::cout << std::setprecision(1) << "   peak memory (VmHWM, read every 10 ms) of golem run with the 30-block, "
              << "k = 5 recovery: " << found.peak_kib / 1024.0 << " MiB (" << found.seconds << " s); bounded at 4, "
              << "no plan, the whole of depth 4 searched: " << none.peak_kib / 1024.0 << " MiB (" << none.seconds
              << " s)\n";
}

/// The standard output of `argv`, run to its end (it must exit 0).
std::string output_of(std::vector<std::string> argv) {
    int pipe_ends[2];
    check(pipe(pipe_ends) == 0, "a pipe");
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipe_ends[1], 1);
    posix_spawn_file_actions_addclose(&actions, pipe_ends[0]);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    pid_t pid = 0;
    check(posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ) == 0, "starting a process");
    posix_spawn_file_actions_destroy(&actions);
    close(pipe_ends[1]);
    std::string out;
    char buffer[4096];
    for (ssize_t n; (n = read(pipe_ends[0], buffer, sizeof buffer)) > 0;) out.append(buffer, static_cast<std::size_t>(n));
    close(pipe_ends[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    check(WIFEXITED(status) && WEXITSTATUS(status) == 0, "a benchmark row's process");
    return out;
}

/// This program's own path, to run a row of section 4 in a process of its own.
std::string own_path() {
    char path[4096];
    const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
    check(n > 0, "finding golem-bench's own path");
    return std::string(path, static_cast<std::size_t>(n));
}

/// The hidden --recovery-row mode: one row's search of section 4 (the
/// median of `runs`), printed on one line for the process that runs the
/// section.  A search of depth 1 first, untimed, so that the row is not
/// timed cold (the domain's first queries, its first action table), as
/// no row was when the rows shared one process.
void recovery_row(std::size_t n, std::size_t k, const char* how, int runs) {
    const golem::Domain d = blocks_with(n);
    time_recovery(d, 1, how);
    std::vector<double> times;
    RecoveryTime r;
    for (int i = 0; i < runs; ++i) {
        r = time_recovery(d, k, how);
        times.push_back(r.seconds);
    }
    std::cout << std::setprecision(17) << median(times) << ' ' << r.situations << ' ' << r.unmade << ' ' << r.plan
              << '\n';
}

/// Row (n, k) of section 4 searched `how`, in a process of its own:
/// a search leaves the process slower for the next ones (at the same
/// instruction counts: docs/performance.md), which would tell on each
/// row what the rows before it did.
RecoveryTime recovery_in_own_process(std::size_t n, std::size_t k, const char* how, int runs) {
    std::istringstream line(output_of({own_path(), "--recovery-row", std::to_string(n), std::to_string(k), how,
                                       std::to_string(runs)}));
    RecoveryTime r;
    line >> r.seconds >> r.situations >> r.unmade;
    std::getline(line >> std::ws, r.plan);
    check(!r.plan.empty(), "a benchmark row's output");  // empty also when the numbers did not read
    return r;
}

/// How many runs a fast row of section 4 takes the median of: one where a
/// run takes seconds.
int fast_runs(std::size_t k) { return k >= 4 ? 1 : 3; }

/// Issue 13's fixed-k scaling: the fast search of each k with 30 and with
/// 60 blocks, in processes of their own taken in turns, so that the
/// machine's slow and fast spells (1.5x apart, minutes long) fall on both
/// alike; medians.
void scaling() {
    std::cout << "   30 against 60 blocks, fast, the two rows' processes in turns (medians of 5 pairs, k = 5: 3):\n  ";
    for (std::size_t k = 1; k <= 5; ++k) {
        std::vector<double> thirty, sixty;
        for (int pair = 0; pair < (k == 5 ? 3 : 5); ++pair) {
            thirty.push_back(recovery_in_own_process(30, k, "fast", fast_runs(k)).seconds);
            sixty.push_back(recovery_in_own_process(60, k, "fast", fast_runs(k)).seconds);
        }
        const double a = median(thirty), b = median(sixty);
        std::cout << std::setprecision(2) << " k = " << k << ": " << a * 1e3 << " / " << b * 1e3 << " ms, "
                  << b / a << "x" << (k < 5 ? ";" : "\n") << std::flush;
    }
    // and issue 13's depth-3 ratio so, the listing's search taking seconds
    std::vector<double> fast, listing;
    for (int pair = 0; pair < 3; ++pair) {
        fast.push_back(recovery_in_own_process(30, 3, "fast", fast_runs(3)).seconds);
        listing.push_back(recovery_in_own_process(30, 3, "reference", 1).seconds);
    }
    const double f = median(fast), l = median(listing);
    std::cout << "   30 blocks, k = 3, fast against the listing, the processes in turns (medians of 3 pairs): "
              << std::setprecision(2) << f * 1e3 << " / " << l * 1e3 << " ms, " << std::setprecision(0) << l / f
              << "x\n";
}

void recoveries(bool smoke) {
    std::cout << "\n4. Recovery: a tower of k blocks put on o2, which the program needs clear\n"
              << "   (N blocks: the paper's 14 and clear distractors on the table; fast: median of 3 runs, or one\n"
              << "    where a run takes seconds; both stopped at 60 s; situations: how many the search made;\n"
              << "    unmade: worlds fast recovery tested and failed without making their situations;\n"
              << "    each row's fast and reference searches in a process of their own)\n"
              << std::setw(4) << "N" << std::setw(3) << "k" << std::setw(12) << "fast ms" << std::setw(12)
              << "situations" << std::setw(10) << "unmade" << std::setw(14) << "reference ms" << std::setw(12)
              << "situations" << std::setw(10) << "ratio" << "  plan\n";
    const std::vector<std::size_t> sizes = smoke ? std::vector<std::size_t>{14} : std::vector<std::size_t>{14, 30, 60};
    for (std::size_t n : sizes) {
        // depth 6 with 30 blocks too: issue 13's target (the listing is not run there)
        const std::size_t deepest = smoke ? 2 : n == 30 ? 6 : 5;
        bool reference_too_slow = false;
        bool fast_too_slow = false;
        for (std::size_t k = 1; k <= deepest && !fast_too_slow; ++k) {
            const RecoveryTime fast = recovery_in_own_process(n, k, "fast", fast_runs(k));
            fast_too_slow = fast.plan == "timeout";
            std::cout << std::fixed << std::setw(4) << n << std::setw(3) << k << std::setprecision(2) << std::setw(12);
            if (fast_too_slow)
                std::cout << "> 60000";
            else
                std::cout << fast.seconds * 1e3;
            std::cout << std::setw(12) << fast.situations << std::setw(10) << fast.unmade;
            if (reference_too_slow) {
                std::cout << std::setw(14) << "(> 60 s)" << std::setw(12) << "" << std::setw(10) << "";
            } else {
                const RecoveryTime ref = recovery_in_own_process(n, k, "reference", 1);
                if (ref.plan == "timeout") {
                    reference_too_slow = true;
                    std::cout << std::setw(14) << "> 60000" << std::setw(12) << ref.situations << std::setw(9)
                              << std::setprecision(0) << ">" << 60.0 / fast.seconds << "x";
                } else {
                    const double ratio = ref.seconds / fast.seconds;
                    std::cout << std::setw(14) << std::setprecision(2) << ref.seconds * 1e3 << std::setw(12)
                              << ref.situations << std::setw(9) << std::setprecision(ratio < 10 ? 1 : 0) << ratio
                              << "x";
                    if (ref.plan != fast.plan) std::cout << " PLANS DIFFER: " << ref.plan;
                }
            }
            std::cout << "  " << fast.plan << std::endl;
        }
    }
    if (!smoke) {
        scaling();
        recovery_memory();
    }
}

/// One off-line Do of `program` (seconds, timed inside Prolog).
double offline_seconds(const golem::Domain& domain, const std::string& program, golem::Evaluator evaluator) {
    const Call timed("bench_offline",
                     {In::atom(domain.module()), In::text(program), In::atom(golem::to_string(evaluator))}, 1,
                     Determinism::Det, kBench);
    return seconds_of(timed.out());
}

/// A whole cautious run of `program` without disturbances (seconds).
double cautious_seconds(const golem::Domain& domain, const std::string& program, golem::MonitorOptions options) {
    golem::Monitor monitor(golem::Program::parse(domain, program), options);
    golem::Status status = golem::Status::Running;
    const double s = seconds([&] { status = monitor.run().status; });
    check(status == golem::Status::Completed, "the planner's cautious run");
    return s;
}

void planner(bool smoke) {
    const auto domain = golem::Domain::load(smoke ? GOLEM_SOURCE_DIR "/tests/domains/book/small_planner.pl"
                                                  : GOLEM_SOURCE_DIR "/domains/planner/planner.pl");
    const std::string program = smoke ? "bfs(4)" : "bfs(9)";
    const int runs = smoke ? 1 : 3;
    golem::MonitorOptions native, regression, listing, race;
    regression.evaluator = golem::Evaluator::Regression;
    listing.lookahead = golem::Lookahead::Reference;
    race.lookahead_inferences = 100000;  // the listing's search outlasts it: the side-by-side race
    std::vector<double> do_native, do_regression, run_native, run_regression, run_race;
    double rss_before = golem_bench::rss_mib();
    for (int i = 0; i < runs; ++i) {
        do_native.push_back(offline_seconds(domain, program, golem::Evaluator::Native));
        do_regression.push_back(offline_seconds(domain, program, golem::Evaluator::Regression));
        run_native.push_back(cautious_seconds(domain, program, native));
        run_regression.push_back(cautious_seconds(domain, program, regression));
    }
    const double rss_runs = golem_bench::rss_mib();
    for (int i = 0; i < runs; ++i) run_race.push_back(cautious_seconds(domain, program, race));
    const double rss_race = golem_bench::rss_mib();
    const double listing_run = cautious_seconds(domain, program, listing);  // once: it searches at every step
    const double dn = median(do_native), dr = median(do_regression), cn = median(run_native),
                 cr = median(run_regression), cx = median(run_race);
    std::cout << "\n5. The book-style planner, " << program << " (median of " << runs << " runs; in-process)\n"
              << std::fixed << std::setprecision(2) << "   one off-line Do: native " << dn << " s, regression " << dr
              << " s\n"
              << "   cautious run, no disturbances (defaults: complete lookahead, witnesses reused): native " << cn
              << " s (" << cn / dn << "x its Do), regression " << cr << " s (" << cr / dr << "x its Do)\n"
              << "   the same with --lookahead-inferences 100000 (the listing's search and the breadth-first one "
                 "side by side): native "
              << cx << " s (" << cx / dn << "x its Do)\n"
              << "   cautious run with the listing's lookahead (searches at every step; 1 run): native " << listing_run
              << " s (" << listing_run / dn << "x its Do)\n"
              << "   resident memory: " << rss_before << " MiB before, " << rss_runs << " MiB after the runs, "
              << rss_race << " MiB after the side-by-side runs\n";
}

/// One cautious step of `program` from s0 (seconds), and the status it
/// leaves.
std::pair<double, golem::Status> first_step(const golem::Domain& domain, const std::string& program,
                                            golem::MonitorOptions options = {}) {
    golem::Monitor monitor(golem::Program::parse(domain, program), options);
    golem::Status status = golem::Status::Running;
    const double s = seconds([&] { status = monitor.step().status; });
    return {s, status};
}

void congolog(bool smoke) {
    const auto branches = golem::Domain::load(GOLEM_BENCH_DIR "/interleavings.pl");
    const int runs = smoke ? 1 : 11;
    std::vector<double> step_times, run_times, stuck_times, stuck_early_times;
    for (int i = 0; i < runs; ++i) {
        const auto [s, status] = first_step(branches, "conc(branch_steps(a), branch_steps(b))");
        check(status == golem::Status::Running, "the first step of two branches");
        step_times.push_back(s);
        golem::Monitor monitor(golem::Program::parse(branches, "conc(branch_steps(a), branch_steps(b))"));
        golem::Status end = golem::Status::Running;
        run_times.push_back(seconds([&] { end = monitor.run().status; }));
        check(end == golem::Status::Completed, "the run of two branches");
    }
    for (int i = 0; i < (smoke ? 1 : 3); ++i) {
        if (!smoke) {  // the listing's search alone runs for 5,000,000 inferences first: seconds under a sanitizer
            const auto [s, status] =
                first_step(branches, "conc(branch_steps(a), conc(branch_steps(b), branch_steps(c)))");
            check(status == golem::Status::Stuck, "stuck detection on three branches");
            stuck_times.push_back(s);
        }
        golem::MonitorOptions early;
        early.lookahead_inferences = 10000;
        const auto [s_early, status_early] =
            first_step(branches, "conc(branch_steps(a), conc(branch_steps(b), branch_steps(c)))", early);
        check(status_early == golem::Status::Stuck, "stuck detection on three branches, early race");
        stuck_early_times.push_back(s_early);
    }
    std::cout << "\n6. ConGolog (tests/bench/interleavings.pl; in-process)\n"
              << std::fixed << std::setprecision(2)
              << "   conc of two branches of 6 actions (924 interleavings), cautious, complete lookahead: first step "
              << median(step_times) * 1e3 << " ms, whole run (12 steps) " << median(run_times) * 1e3
              << " ms (median of " << runs << ")\n"
              << "   three such branches that cannot all finish: stuck after " << median(stuck_times) * 1e3
              << " ms (median of " << stuck_times.size()
              << "; the listing's search for its inference budget, then the breadth-first one); with "
              << "--lookahead-inferences 10000 " << median(stuck_early_times) * 1e3 << " ms\n";

    const auto coffee = golem::Domain::load(GOLEM_SOURCE_DIR "/domains/coffee_robot/coffee_robot.pl");
    const std::size_t steps = smoke ? 300 : 10000;
    golem::MonitorOptions options;
    options.max_steps = steps;
    golem::Monitor monitor(*coffee.default_program(), options);
    monitor.set_exogenous_source(std::make_shared<golem::RandomAdversary>(2026, 0.2, 1));
    LongRun result;
    const double rss_before = golem_bench::rss_mib();
    while (true) {
        golem::StepResult r;
        const double s = seconds([&] { r = monitor.step(); });
        result.record(r, s, 100, 2500);
        if (r.status != golem::Status::Running) {
            result.status = r.status;
            break;
        }
    }
    check(result.status == golem::Status::Stopped, "the coffee robot's long run");
    const std::size_t n = result.step_seconds.size();
    const double start = window_median(result.step_seconds, 0, 100), end = window_median(result.step_seconds, n - 100, n);
    std::cout << std::setprecision(1) << "   coffee robot (domains/coffee_robot), cautious, adversary seed 2026 (rate "
              << "0.2, 1 action): " << n << " steps, " << result.recoveries << " recoveries; step 1-100 "
              << start * 1e6 << " us, steps " << n - 99 << "-" << n << " " << end * 1e6 << " us: end/start "
              << std::setprecision(2) << end / start << "\n"
              << std::setprecision(1) << "   its memory: resident " << rss_before << " MiB before;";
    for (const auto& [step, mib] : result.rss) std::cout << " " << mib << " at step " << step << ";";
    std::cout << " peak " << golem_bench::peak_rss_mib() << " MiB (of the whole benchmark)\n";
}

struct VerifyTime {
    double seconds = 0;
    golem::Verification found;
};

VerifyTime time_verify(const golem::Domain& d, std::size_t disturbances, std::size_t threads, double budget) {
    golem::VerifyOptions options;
    options.pre = "neg(goal)";
    options.disturbances = disturbances;
    options.threads = threads;
    options.seconds = budget;
    VerifyTime t;
    t.seconds = seconds([&] { t.found = golem::verify(*d.default_program(), options); });
    return t;
}

void verify_line(const char* what, std::size_t n, std::size_t k, std::size_t threads, const VerifyTime& t) {
    const auto& c = t.found.counts;
    std::cout << std::fixed << std::setprecision(2) << std::setw(4) << n << std::setw(3) << k << std::setw(4)
              << threads << std::setw(10) << t.seconds << std::setw(11) << c.configurations << std::setw(12)
              << c.disturbances << std::setw(9) << c.worlds << std::setw(10) << std::setprecision(0)
              << static_cast<double>(c.configurations + c.disturbances) / t.seconds << "  "
              << golem::to_string(t.found.verdict) << what << std::endl;
}

void verification(bool smoke) {
    std::cout << "\n7. golem verify: strong correctness of tower : ?(goal), every move and moveToTable possible at "
                 "every\n   monitor call before the goal holds (--pre neg(goal)); N blocks, K disturbances, T "
                 "threads;\n   rate: (configurations + monitor calls with a disturbance) per second; one run each\n"
              << std::setw(4) << "N" << std::setw(3) << "K" << std::setw(4) << "T" << std::setw(10) << "seconds"
              << std::setw(11) << "configs" << std::setw(12) << "disturbed" << std::setw(9) << "worlds"
              << std::setw(10) << "rate/s" << "  answer\n";
    const golem::Domain paper = golem::Domain::load(GOLEM_SOURCE_DIR "/domains/blocks/blocks.pl");
    const double budget = smoke ? 5 : 600;
    verify_line("", 14, 1, 1, time_verify(paper, 1, 1, budget));
    if (smoke) return;
    const VerifyTime one = time_verify(paper, 2, 1, budget);
    verify_line("", 14, 2, 1, one);
    const VerifyTime two = time_verify(paper, 2, 2, budget);
    std::ostringstream speedup;
    speedup << std::fixed << std::setprecision(2) << " (speed-up " << one.seconds / two.seconds << "x)";
    verify_line(speedup.str().c_str(), 14, 2, 2, two);
    const golem::Domain twenty = blocks_with(20);
    verify_line("", 20, 1, 1, time_verify(twenty, 1, 1, budget));
    verify_line(" (a budget of 300 s)", 20, 2, 2, time_verify(twenty, 2, 2, 300));
    std::cout << std::setprecision(1) << "   peak resident " << golem_bench::peak_rss_mib()
              << " MiB (of the whole benchmark)\n";
}

int run_recovery_row(const std::vector<std::string>& row) {
    try {
        load_helpers();
        recovery_row(std::stoul(row[0]), std::stoul(row[1]), row[2].c_str(), std::stoi(row[3]));
        return 0;
    } catch (const golem::Error& e) {
        std::cerr << "golem-bench: " << e.what() << '\n';
        return 2;
    } catch (const std::logic_error& e) {  // std::stoul's
        std::cerr << "golem-bench: --recovery-row N K HOW RUNS: " << e.what() << '\n';
        return 2;
    }
}

int run(bool smoke, const std::string& only, bool huge_pages) {
    try {
        golem_bench::print_machine(std::cout);
        std::cout << "golem-bench" << (smoke ? " --smoke (tiny sizes; not for the record)" : "") << '\n'
                  << "heap in transparent huge pages, as the golem CLI's (golem::prefer_huge_pages): "
                  << (huge_pages ? "yes" : "no") << '\n';
        const auto blocks = golem::Domain::load(GOLEM_SOURCE_DIR "/domains/blocks/blocks.pl");
        const auto cycles = golem::Domain::load(GOLEM_BENCH_DIR "/cycles.pl");
        load_helpers();
        if (only.empty() || only == "paper") paper_trace(blocks, smoke);
        if (only.empty() || only == "queries") queries(blocks, smoke);
        if (only.empty() || only == "long") long_runs(cycles, smoke);
        if (only.empty() || only == "recovery") recoveries(smoke);
        if (only.empty() || only == "planner") planner(smoke);
        if (only.empty() || only == "congolog") congolog(smoke);
        if (only.empty() || only == "verify") verification(smoke);
        return 0;
    } catch (const golem::Error& e) {
        std::cerr << "golem-bench: " << e.what() << '\n';
        return 2;
    }
}

}  // namespace

int main(int argc, char** argv) {
    // as the golem CLI does (golem/heap.hpp); the output says whether the
    // in-process times had it
    const bool huge_pages = golem::prefer_huge_pages();
    bool smoke = false;
    std::string only;
    std::vector<std::string> row;  // --recovery-row N K HOW RUNS (section 4 runs itself so, row by row)
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--smoke") == 0) {
            smoke = true;
        } else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
            only = argv[++i];
        } else if (std::strcmp(argv[i], "--recovery-row") == 0 && i + 4 < argc) {
            row.assign(argv + i + 1, argv + i + 5);
            i += 4;
        } else {
            std::cerr << "usage: golem-bench [--smoke] [--only paper|queries|long|recovery|planner|congolog|verify]\n";
            return 2;
        }
    }
    // Regression over a history of 10,000 actions recurses deeply, also
    // in C: run on a thread with a large stack.
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, 1024UL * 1024 * 1024);
    struct Job {
        bool smoke;
        std::string only;
        bool huge_pages;
        std::vector<std::string> row;
        int status;
    } job{smoke, only, huge_pages, row, 0};
    pthread_t thread;
    if (pthread_create(&thread, &attr, [](void* p) -> void* {
            auto* j = static_cast<Job*>(p);
            j->status = j->row.empty() ? run(j->smoke, j->only, j->huge_pages) : run_recovery_row(j->row);
            return nullptr;
        }, &job) != 0)
        return 2;
    pthread_join(thread, nullptr);
    return job.status;
}
