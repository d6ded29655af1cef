// golem: run a Golog program on-line under the execution monitor of De
// Giacomo, Reiter & Soutchanski (KR'98).  See docs/design.md, "The run contract".
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "golem/golem.hpp"
#include "interrupt.hpp"
#include "options.hpp"
#include "report.hpp"
#include "serve.hpp"
#include "verify.hpp"

namespace {

using golem_cli::RunOptions;

/// CLI::Range lets NaN through (every comparison with it is false).
const CLI::Validator finite_number(
    [](std::string& text) {
        double value = 0;
        return CLI::detail::lexical_cast(text, value) && std::isfinite(value) ? std::string()
                                                                               : "not a finite number: " + text;
    },
    "FINITE");

/// A seed is written in decimal digits and fits 64 bits (CLI11 would
/// wrap -5 around, and parse 1e3 as a number).
const CLI::Validator seed_number(
    [](std::string& text) {
        const bool digits = !text.empty() && text.size() <= 20 &&
                            text.find_first_not_of("0123456789") == std::string::npos;
        if (digits && (text.size() < 20 || text <= "18446744073709551615")) return std::string();
        return "a seed is a whole number from 0 to 18446744073709551615, not " + text;
    },
    "SEED");

void add_common_options(CLI::App& command, RunOptions& o) {
    command.add_option("DOMAIN", o.domain, "Domain file (Prolog; see docs/design.md, The domain file)")->required();
    command.add_option("--program", o.program,
                       "Golog program to run, in the paper's syntax (default: the domain's default_program/1)");
    command.add_flag("--trusted-domain", o.trusted_domain,
                     "Load a domain you trust as Prolog loads it (any directive, library and code); by default a "
                     "domain file is read as data first and must keep to the domain contract");
}

/// The options of the monitor: golem run's, and golem verify's for the
/// monitor it checks.
void add_monitor_options(CLI::App& command, RunOptions& o) {
    command.add_option("--mode", o.mode, "On-line interpreter: cautious (looks ahead, Section 3) or brave")
        ->check(CLI::IsMember(golem::names_of<golem::Mode>()))
        ->capture_default_str();
    using Limits = golem::MonitorOptions;
    command.add_option("--max-recovery", o.max_recovery, "Longest recovery plan to search for")
        ->check(CLI::Range(std::size_t{0}, Limits::kMaxRecoveryLength))
        ->capture_default_str();
    command.add_option("--recovery", o.recovery,
                       "Recovery search: fast (breadth-first over distinct world states), reference (the "
                       "paper's iterative deepening; the same plans), or undo-first (undo the disturbance "
                       "when the domain declares undo/3: not necessarily shortest)")
        ->check(CLI::IsMember(golem::names_of<golem::Recovery>()))
        ->capture_default_str();
    command.add_option("--lookahead", o.lookahead,
                       "Termination check of the cautious interpreter and the monitor: complete (the paper's "
                       "depth-first search, then a complete one where that does not answer) or reference "
                       "(depth-first only; may never return)")
        ->check(CLI::IsMember(golem::names_of<golem::Lookahead>()))
        ->capture_default_str();
    command.add_option("--recovery-nodes", o.recovery_nodes,
                       "Most situations one recovery may test (0: no limit)")
        ->check(CLI::Range(std::size_t{0}, Limits::kMaxCount))
        ->capture_default_str();
    command.add_option("--lookahead-inferences", o.lookahead_inferences,
                       "Prolog inferences the paper's depth-first lookahead may use before the complete "
                       "check takes over")
        ->check(CLI::Range(std::size_t{1}, Limits::kMaxCount))
        ->capture_default_str();
    command.add_option("--recovery-seconds", o.recovery_seconds,
                       "Most seconds one recovery may take (0: no limit)")
        ->check(CLI::Range(0.0, Limits::kMaxSeconds) & finite_number)
        ->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
    golem::prefer_huge_pages();  // first: before threads start and the heap fills
    golem_cli::SignalWatcher::start();  // before any other thread starts, so that all inherit the mask
    CLI::App app{"golem: Golog programs on-line under an execution monitor (De Giacomo, Reiter & Soutchanski, KR'98)"};
    app.require_subcommand(1);
    RunOptions o;

    CLI::App* run_command = app.add_subcommand("run", "Run a program on-line under the execution monitor");
    add_common_options(*run_command, o);
    add_monitor_options(*run_command, o);
    auto* exo = run_command->add_option("--exo", o.exo_file,
                                        "Exogenous programs, one per line, one consumed after every step "
                                        "(noOp: nothing; % or # starts a comment line)");
    auto* interactive = run_command->add_flag("--interactive", o.interactive,
                                              "Ask for each exogenous program at the paper's prompt on stdin");
    exo->excludes(interactive);
    auto* adversary = run_command->add_option("--adversary", o.adversary_seed,
                                              "Run against a seeded random adversary instead of --exo/--interactive "
                                              "(the seed: 0 to 2^64-1)")
                          ->check(seed_number);
    adversary->excludes(exo)->excludes(interactive);
    run_command->add_option("--adversary-rate", o.adversary_rate,
                            "Probability that the adversary acts after a step")
        ->check(CLI::Range(0.0, 1.0))
        ->needs(adversary)
        ->capture_default_str();
    run_command->add_option("--adversary-length", o.adversary_length,
                            "Most actions in one adversary program")
        ->check(CLI::Range(std::size_t{1}, golem::RandomAdversary::kMaxLength))
        ->needs(adversary)
        ->capture_default_str();
    run_command->add_option("--evaluator", o.evaluator,
                            "Fluent evaluator: native (fast, the default when the domain allows it) or "
                            "regression (the paper's); both give the same answers")
        ->check(CLI::IsMember(golem::names_of<golem::Evaluator>()));
    run_command->add_option("--trace", o.trace,
                            "Trace format: text (as the paper prints), steps (numbered steps, who acted, what each "
                            "changed, and a summary) or jsonl")
        ->check(CLI::IsMember({"text", "steps", "jsonl"}))
        ->capture_default_str();
    run_command->add_flag("--quiet", o.quiet, "Print only the summary of --trace steps (implies --trace steps)");
    run_command->add_flag("--world", o.world,
                          "JSONL trace: the initial and final world, what each step and disturbance added and "
                          "removed, and who acted (robot or recovery)");
    run_command->add_option("--trace-file", o.trace_output,
                            "Write the trace to this file (flushed after every line, synced to disk at the end) "
                            "instead of standard output");
    run_command->add_option("--situation-limit", o.situation_limit,
                            "Newest actions of a situation each step of the trace prints (longer ones are "
                            "abbreviated; the final situation prints in full; 0: no limit)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    using Limits = golem::MonitorOptions;
    run_command->add_option("--max-steps", o.max_steps,
                            "Stop the run (status stopped) after this many steps (0: no limit); how a program "
                            "that never terminates ends")
        ->check(CLI::Range(std::size_t{0}, Limits::kMaxCount))
        ->capture_default_str();

    CLI::App* replay_command = app.add_subcommand(
        "replay", "Re-run a recorded JSONL trace with its exogenous programs and options, and compare every event");
    replay_command->add_option("TRACE", o.trace_file, "A trace written by golem run --trace jsonl")->required();
    replay_command->add_flag("--trusted-domain", o.trusted_domain,
                             "Load the trace's domain as a trusted one (see golem run --help)");
    replay_command->add_option("--domain", o.domain,
                               "Replay against this domain file instead of the recorded one (an edited copy)");

    golem_cli::ReportOptions report_options;
    CLI::App* report_command = app.add_subcommand(
        "report", "Write a recorded run (golem run --trace jsonl --world) as one HTML page to step through");
    report_command->add_option("TRACE", report_options.trace_file, "A trace written with --trace jsonl --world")
        ->required();
    report_command->add_option("-o,--output", report_options.output, "The page to write (default: TRACE as .html)");

    golem_cli::ServeOptions serve_options;
    CLI::App* serve_command = app.add_subcommand(
        "serve", "Serve the monitor over JSON lines on standard input and output, or on a Unix socket (docs/serve.md)");
    serve_command->add_option("--socket", serve_options.socket,
                              "Listen on this Unix domain socket path instead (one client at a time)");

    golem_cli::VerifyCliOptions verify_options;
    CLI::App* verify_command = app.add_subcommand(
        "verify", "Check a correctness property of Section 6 on every run within bounds, or find the shortest "
                  "counterexample (docs/design.md, golem verify)");
    add_common_options(*verify_command, o);
    add_monitor_options(*verify_command, o);
    golem::VerifyOptions& bounds = verify_options.bounds;
    verify_command->add_option("--property", verify_options.property,
                               "weak (a program Monitor gives can still end where P holds), strong (Monitor always "
                               "gives one), even-stronger (and all its executions end where P holds), system (every "
                               "monitored run that terminates ends where P holds)")
        ->check(CLI::IsMember(golem::names_of<golem::Property>()))
        ->capture_default_str();
    verify_command->add_option("--post", bounds.post,
                               "P, the condition a run must end in (default: the test the program ends in)");
    verify_command->add_option("--pre", bounds.pre,
                               "Q, a condition on the situation before a disturbance: only monitor calls where it "
                               "holds are checked (default: all)");
    verify_command->add_option("--disturbances", bounds.disturbances,
                               "Most disturbances (non-empty exogenous programs) on one run")
        ->check(CLI::Range(std::size_t{0}, std::size_t{1000}))
        ->capture_default_str();
    verify_command->add_option("--exo-length", bounds.exo_length,
                               "Most exogenous actions in one disturbance, each possible where it happens")
        ->check(CLI::Range(std::size_t{1}, std::size_t{100}))
        ->capture_default_str();
    verify_command->add_option("--exo-actions", bounds.exo_actions,
                               "The exogenous actions tried, as terms separated by commas; instances of them are "
                               "tried (move(_, m1), moveToTable(n)); default: every declared one");
    verify_command->add_option("--max-steps", bounds.max_steps, "Most steps of one run (0: no limit)")
        ->check(CLI::Range(std::size_t{0}, Limits::kMaxCount))
        ->capture_default_str();
    verify_command->add_option("--max-configurations", bounds.max_configurations,
                               "Most configurations examined before the answer is unknown (0: no limit)")
        ->check(CLI::Range(std::size_t{0}, Limits::kMaxCount))
        ->capture_default_str();
    verify_command->add_option("--seconds", bounds.seconds, "Most seconds before the answer is unknown (0: no limit)")
        ->check(CLI::Range(0.0, Limits::kMaxSeconds) & finite_number)
        ->capture_default_str();
    verify_command->add_option("--threads", bounds.threads,
                               "Threads examining configurations side by side (one Prolog engine each; the answer "
                               "is the same)")
        ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
        ->capture_default_str();
    verify_command->add_option("--counterexample", verify_options.counterexample,
                               "When it fails, write PREFIX.exo (for golem run --exo) and PREFIX.jsonl (its trace, "
                               "for golem report)");
    verify_command->add_flag("--json", verify_options.json, "Print the answer as one JSON line");

    CLI::App* check_command =
        app.add_subcommand("check", "Load a domain (and a program and exogenous file) and report problems");
    add_common_options(*check_command, o);
    check_command->add_option("--exo", o.exo_file, "Exogenous file to check");

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return golem_cli::kBadInput;
    }

    try {
        if (*run_command) return golem_cli::run(o);
        if (*replay_command) return golem_cli::replay(o);
        if (*serve_command) return golem_cli::serve(serve_options);
        if (*report_command) return golem_cli::report(report_options);
        if (*verify_command) return golem_cli::verify(o, verify_options);
        return golem_cli::check(o);
    } catch (const golem::Error& e) {
        std::cerr << "golem: error: " << e.what() << '\n';
        return golem_cli::kBadInput;
    } catch (const std::exception& e) {
        std::cerr << "golem: internal error: " << e.what() << '\n';
        return golem_cli::kBadInput;
    }
}
