// golem: run a Golog program on-line under the execution monitor of De
// Giacomo, Reiter & Soutchanski (KR'98).  See DESIGN.md, "The run contract".
#include <CLI/CLI.hpp>

#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "golem/golem.hpp"

namespace {

/// Exit statuses of the run contract.
enum ExitStatus : int { kCompleted = 0, kNotCompleted = 1, kBadInput = 2 };

struct RunOptions {
    std::string domain;
    std::string program;
    std::string mode = "cautious";
    std::string exo_file;
    bool interactive = false;
    std::string evaluator;  // empty: native when the domain allows it
    std::string trace = "text";
    std::size_t max_recovery = golem::MonitorOptions{}.max_recovery;
    std::string recovery = "fast";
    std::string lookahead = "complete";
    std::size_t recovery_nodes = golem::MonitorOptions{}.recovery_nodes;
    double recovery_seconds = 0;
    std::size_t lookahead_inferences = golem::MonitorOptions{}.lookahead_inferences;
    std::optional<std::uint64_t> adversary_seed;
    double adversary_rate = 0.25;
    std::size_t adversary_length = 3;
};

void print_warnings(const golem::Domain& domain) {
    for (const auto& warning : domain.warnings()) std::cerr << "warning: " << warning << '\n';
}

golem::Program program_of(const golem::Domain& domain, const std::string& text) {
    if (!text.empty()) return golem::Program::parse(domain, text);
    if (auto program = domain.default_program()) return *program;
    throw golem::ProgramError(domain.file().string() +
                              ": no --program given and the domain declares no default_program/1");
}

int exit_status(golem::Status status) {
    switch (status) {
        case golem::Status::Completed: return kCompleted;
        case golem::Status::Stuck:
        case golem::Status::Unrecoverable:
        case golem::Status::Stopped: return kNotCompleted;
        case golem::Status::Failed:
        case golem::Status::Running: return kBadInput;
    }
    return kBadInput;
}

int run(const RunOptions& o) {
    const golem::Domain domain = golem::Domain::load(o.domain);
    print_warnings(domain);
    const golem::Program program = [&] {
        try {
            return program_of(domain, o.program);
        } catch (const golem::ProgramError& e) {
            throw golem::ProgramError(std::string("--program: ") + e.what());
        }
    }();

    golem::MonitorOptions options;
    options.mode = o.mode == "brave" ? golem::Mode::Brave : golem::Mode::Cautious;
    if (o.evaluator.empty())
        options.evaluator = domain.native_problem() ? golem::Evaluator::Regression : golem::Evaluator::Native;
    else
        options.evaluator = o.evaluator == "native" ? golem::Evaluator::Native : golem::Evaluator::Regression;
    options.max_recovery = o.max_recovery;
    options.recovery = o.recovery == "reference"    ? golem::Recovery::Reference
                       : o.recovery == "undo-first" ? golem::Recovery::UndoFirst
                                                    : golem::Recovery::Fast;
    options.lookahead = o.lookahead == "reference" ? golem::Lookahead::Reference : golem::Lookahead::Complete;
    options.recovery_nodes = o.recovery_nodes;
    options.recovery_seconds = o.recovery_seconds;
    options.lookahead_inferences = o.lookahead_inferences;

    golem::Monitor monitor(program, options);
    const bool jsonl = o.trace == "jsonl";
    std::string source = "none";
    if (o.adversary_seed) {
        monitor.set_exogenous_source(
            std::make_shared<golem::RandomAdversary>(*o.adversary_seed, o.adversary_rate, o.adversary_length));
        std::ostringstream description;
        description << "adversary(seed=" << *o.adversary_seed << ",rate=" << o.adversary_rate
                    << ",length=" << o.adversary_length << ")";
        source = description.str();
    } else if (!o.exo_file.empty()) {
        source = "exo(" + o.exo_file + ")";
        monitor.set_exogenous_source(
            std::make_shared<golem::ScriptedExogenous>(golem::ScriptedExogenous::from_file(domain, o.exo_file)));
    } else if (o.interactive) {
        // With a JSONL trace on stdout, the prompt goes to stderr.
        monitor.set_exogenous_source(
            std::make_shared<golem::InteractiveExogenous>(std::cin, jsonl ? std::cerr : std::cout));
        source = "interactive";
    }
    if (jsonl)
        monitor.add_observer(std::make_shared<golem::JsonlTrace>(std::cout, o.domain, source));
    else
        monitor.add_observer(std::make_shared<golem::TextTrace>(std::cout, !o.interactive));
    return exit_status(monitor.run().status);
}

int check(const RunOptions& o) {
    const golem::Domain domain = golem::Domain::load(o.domain);
    print_warnings(domain);
    if (!o.program.empty()) golem::Program::parse(domain, o.program);
    if (!o.exo_file.empty()) golem::ScriptedExogenous::from_file(domain, o.exo_file);
    std::cout << domain.file().string() << ": ok\n";
    return kCompleted;
}

void add_common_options(CLI::App& command, RunOptions& o) {
    command.add_option("DOMAIN", o.domain, "Domain file (Prolog, see DESIGN.md)")->required();
    command.add_option("--program", o.program,
                       "Golog program to run, in the paper's syntax (default: the domain's default_program/1)");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"golem: Golog programs on-line under an execution monitor (De Giacomo, Reiter & Soutchanski, KR'98)"};
    app.require_subcommand(1);
    RunOptions o;

    CLI::App* run_command = app.add_subcommand("run", "Run a program on-line under the execution monitor");
    add_common_options(*run_command, o);
    run_command->add_option("--mode", o.mode, "On-line interpreter: cautious (looks ahead, Section 3) or brave")
        ->check(CLI::IsMember({"cautious", "brave"}))
        ->capture_default_str();
    auto* exo = run_command->add_option("--exo", o.exo_file,
                                        "Exogenous programs, one per line, one consumed after every step "
                                        "(noOp: nothing; % or # starts a comment line)");
    auto* interactive = run_command->add_flag("--interactive", o.interactive,
                                              "Ask for each exogenous program at the paper's prompt on stdin");
    exo->excludes(interactive);
    auto* adversary = run_command->add_option("--adversary", o.adversary_seed,
                                              "Run against a seeded random adversary instead of --exo/--interactive");
    adversary->excludes(exo)->excludes(interactive);
    run_command->add_option("--adversary-rate", o.adversary_rate,
                            "Probability that the adversary acts after a step")
        ->check(CLI::Range(0.0, 1.0))
        ->needs(adversary)
        ->capture_default_str();
    run_command->add_option("--adversary-length", o.adversary_length,
                            "Most actions in one adversary program")
        ->check(CLI::PositiveNumber)
        ->needs(adversary)
        ->capture_default_str();
    run_command->add_option("--evaluator", o.evaluator,
                            "Fluent evaluator: native (fast, the default when the domain allows it) or "
                            "regression (the paper's); both give the same answers")
        ->check(CLI::IsMember({"native", "regression"}));
    run_command->add_option("--trace", o.trace, "Trace format: text (as the paper prints) or jsonl")
        ->check(CLI::IsMember({"text", "jsonl"}))
        ->capture_default_str();
    run_command->add_option("--max-recovery", o.max_recovery, "Longest recovery plan to search for")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    run_command->add_option("--recovery", o.recovery,
                            "Recovery search: fast (breadth-first over distinct world states), reference (the "
                            "paper's iterative deepening; the same plans), or undo-first (undo the disturbance "
                            "when the domain declares undo/3: not necessarily shortest)")
        ->check(CLI::IsMember({"fast", "reference", "undo-first"}))
        ->capture_default_str();
    run_command->add_option("--lookahead", o.lookahead,
                            "Termination check of the cautious interpreter and the monitor: complete (the paper's "
                            "depth-first search, then a complete one where that does not answer) or reference "
                            "(depth-first only; may never return)")
        ->check(CLI::IsMember({"complete", "reference"}))
        ->capture_default_str();
    run_command->add_option("--recovery-nodes", o.recovery_nodes,
                            "Most world states one recovery may visit (0: no limit)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    run_command->add_option("--lookahead-inferences", o.lookahead_inferences,
                            "Prolog inferences the paper's depth-first lookahead may use before the complete "
                            "check takes over")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    run_command->add_option("--recovery-seconds", o.recovery_seconds,
                            "Most seconds one recovery may take (0: no limit)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();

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
        return kBadInput;
    }

    try {
        if (*run_command) return run(o);
        return check(o);
    } catch (const golem::Error& e) {
        std::cerr << "golem: error: " << e.what() << '\n';
        return kBadInput;
    } catch (const std::exception& e) {
        std::cerr << "golem: internal error: " << e.what() << '\n';
        return kBadInput;
    }
}
