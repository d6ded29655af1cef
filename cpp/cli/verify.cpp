#include "verify.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace golem_cli {

namespace {

/// Shows the search's progress on one line of stderr (a terminal).
void show_progress(const golem::SearchProgress& p) {
    if (p.search != golem::SearchProgress::Search::Verify) return;
    std::ostringstream line;
    line << "\rverifying: " << p.tested << " configurations and monitor calls, runs of up to " << p.depth << " steps, "
         << static_cast<long long>(static_cast<double>(p.tested) / std::max(p.seconds, 1e-3)) << "/s, " << std::fixed
         << std::setprecision(1) << p.seconds << " s\033[K";
    std::cerr << line.str() << std::flush;
}

/// A word for the shell, in single quotes when it needs them.
std::string shell_word(const std::string& word) {
    if (word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=") ==
        std::string::npos)
        return word;
    std::string quoted = "'";
    for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

/// The golem run command that replays the counterexample: the program and
/// the monitor options given, and the exogenous file.
std::string replay_command(const RunOptions& run, const std::string& exo_path) {
    const RunOptions defaults;
    std::ostringstream command;
    command << "golem run " << shell_word(run.domain);
    if (run.program) command << " --program " << shell_word(*run.program);
    if (run.trusted_domain) command << " --trusted-domain";
    if (run.mode != defaults.mode) command << " --mode " << run.mode;
    if (run.max_recovery != defaults.max_recovery) command << " --max-recovery " << run.max_recovery;
    if (run.recovery != defaults.recovery) command << " --recovery " << run.recovery;
    if (run.lookahead != defaults.lookahead) command << " --lookahead " << run.lookahead;
    if (run.recovery_nodes != defaults.recovery_nodes) command << " --recovery-nodes " << run.recovery_nodes;
    if (run.recovery_seconds != defaults.recovery_seconds) command << " --recovery-seconds " << run.recovery_seconds;
    if (run.lookahead_inferences != defaults.lookahead_inferences)
        command << " --lookahead-inferences " << run.lookahead_inferences;
    command << " --exo " << shell_word(exo_path);
    return command.str();
}

/// The counterexample as files: the exogenous programs, one per monitor
/// call, and the JSONL trace (with the world, for golem report) of
/// golem run --exo replaying them.
void write_counterexample(const golem::Program& program, const golem::MonitorOptions& monitor_options,
                          const RunOptions& run, const golem::Verification& found, const std::string& prefix) {
    const std::string exo_path = prefix + ".exo";
    const std::string trace_path = prefix + ".jsonl";
    {
        std::ofstream exo(exo_path, std::ios::out | std::ios::trunc);
        exo << "% golem verify's counterexample: " << found.message << "\n"
            << "% one exogenous program per monitor call (after each step); replay it with\n"
            << "% " << replay_command(run, exo_path) << "\n";
        for (const auto& line : found.exogenous) exo << line << ".\n";
        if (!exo.flush()) throw golem::Error(exo_path + ": cannot write the counterexample");
    }
    golem::Monitor monitor(program, monitor_options);
    monitor.set_exogenous_source(
        std::make_shared<golem::ScriptedExogenous>(golem::ScriptedExogenous::from_file(program.domain(), exo_path)));
    std::ofstream trace(trace_path, std::ios::out | std::ios::trunc);
    auto observer = std::make_shared<golem::JsonlTrace>(trace, run.domain, "exo(" + exo_path + ")");
    observer->with_world(true);
    monitor.add_observer(observer);
    monitor.run();
    if (!trace.flush()) throw golem::Error(trace_path + ": cannot write the counterexample's trace");
}

nlohmann::ordered_json counts_json(const golem::VerifyCounts& c) {
    return {{"configurations", c.configurations},
            {"disturbances", c.disturbances},
            {"worlds", c.worlds},
            {"final", c.final},
            {"stuck", c.stuck},
            {"unrecoverable", c.unrecoverable},
            {"cut", c.cut},
            {"depth", c.depth}};
}

}  // namespace

int verify(const RunOptions& run, const VerifyCliOptions& cli) {
    const golem::Domain domain = golem::Domain::load(run.domain, golem::LoadOptions{run.trusted_domain});
    for (const auto& warning : domain.warnings()) std::cerr << "warning: " << warning << '\n';
    if (domain.native_problem())
        throw golem::UsageError("golem verify identifies worlds in the native store, which cannot run " + run.domain +
                                ": " + *domain.native_problem());
    const golem::Program program = program_of(domain, run.program);
    golem::VerifyOptions options = cli.bounds;
    options.property = *golem::from_string<golem::Property>(cli.property);
    options.monitor = monitor_options(run, domain);
    options.monitor.max_steps = options.max_steps;
    if (::isatty(STDERR_FILENO)) options.on_progress = show_progress;
    const golem::Verification found = golem::verify(program, options);
    if (::isatty(STDERR_FILENO)) std::cerr << "\r\033[K" << std::flush;
    if (found.verdict == golem::Verdict::Fails && !cli.counterexample.empty())
        write_counterexample(program, options.monitor, run, found, cli.counterexample);
    if (cli.json) {
        nlohmann::ordered_json line = {{"event", "verdict"},
                               {"verdict", golem::to_string(found.verdict)},
                               {"property", cli.property},
                               {"message", found.message},
                               {"counts", counts_json(found.counts)}};
        if (found.verdict == golem::Verdict::Fails) {
            line["step"] = found.step;
            line["exogenous"] = found.exogenous;
            if (!cli.counterexample.empty()) {
                line["exo_file"] = cli.counterexample + ".exo";
                line["trace_file"] = cli.counterexample + ".jsonl";
                line["replay"] = replay_command(run, cli.counterexample + ".exo");
            }
        }
        if (found.verdict == golem::Verdict::Unknown) line["budget"] = found.budget;
        std::cout << line.dump() << '\n';
    } else {
        std::cout << found.message << '\n';
        if (found.verdict == golem::Verdict::Fails) {
            std::cout << "counterexample: the exogenous programs after each step, up to step " << found.step << ":\n";
            for (std::size_t i = 0; i < found.exogenous.size(); ++i)
                std::cout << "  " << (i + 1) << ": " << found.exogenous[i] << '\n';
            if (!cli.counterexample.empty())
                std::cout << "written to " << cli.counterexample << ".exo ("
                          << replay_command(run, cli.counterexample + ".exo") << " replays it) and "
                          << cli.counterexample << ".jsonl (golem report draws it)\n";
        }
    }
    std::cout.flush();
    switch (found.verdict) {
        case golem::Verdict::Holds:
            return kCompleted;
        case golem::Verdict::Fails:
            return kNotCompleted;
        case golem::Verdict::Unknown:
            return kBudgetExhausted;
    }
    return kBadInput;
}

}  // namespace golem_cli
