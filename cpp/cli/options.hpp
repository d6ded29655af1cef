// The golem CLI's options, and the monitor options they stand for.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "golem/golem.hpp"

namespace golem_cli {

/// Exit statuses of the run contract (docs/design.md), and 130 for a run
/// interrupted by SIGINT.
enum ExitStatus : int { kCompleted = 0, kNotCompleted = 1, kBadInput = 2, kBudgetExhausted = 3, kInterrupted = 130 };

struct RunOptions {
    std::string domain;
    bool trusted_domain = false;
    std::optional<std::string> program;  // none: the domain's default_program/1
    std::string mode = "cautious";
    std::string exo_file;
    bool interactive = false;
    std::string evaluator;  // empty: native when the domain allows it
    std::string trace = "text";
    std::size_t situation_limit = golem::kTraceSituationLimit;
    std::size_t max_recovery = golem::MonitorOptions{}.max_recovery;
    std::string recovery = "fast";
    std::string lookahead = "complete";
    std::size_t recovery_nodes = golem::MonitorOptions{}.recovery_nodes;
    double recovery_seconds = 0;
    std::size_t max_steps = 0;
    bool quiet = false;  // --trace steps, the summary alone
    bool world = false;  // JSONL: world states
    std::size_t lookahead_inferences = golem::MonitorOptions{}.lookahead_inferences;
    std::optional<std::uint64_t> adversary_seed;
    double adversary_rate = 0.25;
    std::size_t adversary_length = 3;
    std::string trace_file;    // replay: the recorded trace
    std::string trace_output;  // run: where the trace goes (empty: stdout)
};

/// The monitor options of a run (the evaluator defaults to native when the
/// domain allows it).
golem::MonitorOptions monitor_options(const RunOptions& o, const golem::Domain& domain);

/// The program of --program, or the domain's default_program/1; throws
/// golem::ProgramError naming the option.
golem::Program program_of(const golem::Domain& domain, const std::optional<std::string>& text);

/// golem run, golem check, golem replay.
int run(const RunOptions& o);
int check(const RunOptions& o);
int replay(const RunOptions& o);

}  // namespace golem_cli
