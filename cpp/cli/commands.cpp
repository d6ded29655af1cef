#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

#include "interrupt.hpp"
#include "options.hpp"
#include "input_files.hpp"
#include "options_json.hpp"
#include "trace_file.hpp"

namespace golem_cli {

namespace {

void print_warnings(const golem::Domain& domain) {
    for (const auto& warning : domain.warnings()) std::cerr << "warning: " << warning << '\n';
}

int exit_status(golem::Status status) {
    switch (status) {
        case golem::Status::Completed: return kCompleted;
        case golem::Status::Stuck:
        case golem::Status::Unrecoverable:
        case golem::Status::Stopped: return kNotCompleted;
        case golem::Status::BudgetExhausted: return kBudgetExhausted;
        case golem::Status::Failed:
        case golem::Status::Running: return kBadInput;
    }
    return kBadInput;
}

/// Shows a long search's progress on one line of stderr when stderr is a
/// terminal, and clears it before the run prints on.
class ProgressOnTerminal : public golem::Observer {
public:
    void on_search_progress(const golem::SearchProgress& p) override {
        const bool recovery = p.search == golem::SearchProgress::Search::Recovery;
        std::ostringstream line;
        line << '\r' << (recovery ? "recovering: " : "looking ahead: ") << p.tested
             << (recovery ? " worlds tested, plans of length " + std::to_string(p.depth) : " configurations tested")
             << ", " << static_cast<long long>(static_cast<double>(p.tested) / std::max(p.seconds, 1e-3)) << "/s, "
             << std::fixed << std::setprecision(1) << p.seconds << " s\033[K";
        std::cerr << line.str() << std::flush;
        shown_ = true;
    }
    void on_step(const golem::Step&) override { clear(); }
    void on_exogenous(const golem::Step&, const golem::ExogenousReport&) override { clear(); }
    void on_end(const golem::Outcome&) override { clear(); }

private:
    void clear() {
        if (shown_) std::cerr << "\r\033[K" << std::flush;
        shown_ = false;
    }
    bool shown_ = false;
};

/// Runs the monitor to its end, SIGINT/SIGTERM stopping it cleanly.
int run_monitor(golem::Monitor& monitor) {
    StopOnSignal guard(monitor);
    const golem::Status status = monitor.run().status;
    if (status == golem::Status::Stopped && guard.signalled()) return kInterrupted;
    return exit_status(status);
}

}  // namespace

golem::Program program_of(const golem::Domain& domain, const std::optional<std::string>& text) {
    if (text) {
        if (text->find_first_not_of(" \t\r\n") == std::string::npos)
            throw golem::ProgramError("--program: the program is empty (leave the option out to run the domain's "
                                      "default_program/1)");
        try {
            return golem::Program::parse(domain, *text);
        } catch (const golem::ProgramError& e) {
            throw golem::ProgramError(std::string("--program: ") + e.what());
        }
    }
    if (auto program = domain.default_program()) return *program;
    throw golem::ProgramError(domain.file().string() +
                              ": no --program given and the domain declares no default_program/1");
}

/// The value of a name the CLI11 options already checked.
template <typename Enum>
Enum named(const std::string& name) {
    if (const auto value = golem::from_string<Enum>(name)) return *value;
    throw golem::UsageError("internal error: no such option value " + name);
}

golem::MonitorOptions monitor_options(const RunOptions& o, const golem::Domain& domain) {
    golem::MonitorOptions options;
    options.mode = named<golem::Mode>(o.mode);
    if (o.evaluator.empty())
        options.evaluator = domain.native_problem() ? golem::Evaluator::Regression : golem::Evaluator::Native;
    else
        options.evaluator = named<golem::Evaluator>(o.evaluator);
    options.max_recovery = o.max_recovery;
    options.recovery = named<golem::Recovery>(o.recovery);
    options.lookahead = named<golem::Lookahead>(o.lookahead);
    options.recovery_nodes = o.recovery_nodes;
    options.recovery_seconds = o.recovery_seconds;
    options.lookahead_inferences = o.lookahead_inferences;
    options.max_steps = o.max_steps;
    return options;
}

namespace {

/// Where a run's trace goes: standard output, or a file it writes and
/// syncs to disk when the run ends.
class TraceOutput {
public:
    explicit TraceOutput(const std::string& path) : path_(path) {
        if (path_.empty()) return;
        file_.open(path_, std::ios::out | std::ios::trunc);
        if (!file_) throw golem::Error(path_ + ": cannot write the trace file (" + std::strerror(errno) + ")");
    }
    std::ostream& stream() { return path_.empty() ? std::cout : file_; }
    /// Flushed and on disk; throws golem::Error when it could not be written.
    void finish() {
        stream().flush();
        const bool written = static_cast<bool>(stream());
        if (!path_.empty()) {
            file_.close();
            const int fd = ::open(path_.c_str(), O_RDONLY);
            const bool synced = fd >= 0 && ::fsync(fd) == 0;
            if (fd >= 0) ::close(fd);
            if (!written || file_.fail() || !synced)
                throw golem::Error(path_ + ": the trace could not be written in full");
        } else if (!written) {
            throw golem::Error("the trace could not be written to standard output (" + std::string(std::strerror(errno)) +
                               ")");
        }
    }

private:
    std::string path_;
    std::ofstream file_;
};

}  // namespace

int run(const RunOptions& o) {
    TraceOutput trace(o.trace_output);
    const golem::Domain domain = golem::Domain::load(o.domain, golem::LoadOptions{o.trusted_domain});
    print_warnings(domain);
    golem::Monitor monitor(program_of(domain, o.program), monitor_options(o, domain));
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
    }
    InterruptibleStdin input_buffer;
    std::istream input(&input_buffer);
    if (o.interactive) {
        // With a JSONL trace on stdout, the prompt goes to stderr.
        monitor.set_exogenous_source(std::make_shared<golem::InteractiveExogenous>(
            input, jsonl && o.trace_output.empty() ? std::cerr : std::cout));
        source = "interactive";
    }
    std::ostream& out = trace.stream();
    if (o.world && !jsonl) throw golem::UsageError("--world is for the JSONL trace (--trace jsonl)");
    // first, so that its line is cleared before a trace prints
    if (::isatty(STDERR_FILENO)) monitor.add_observer(std::make_shared<ProgressOnTerminal>());
    if (jsonl) {
        auto observer = std::make_shared<golem::JsonlTrace>(out, o.domain, source, o.situation_limit);
        observer->with_world(o.world);
        monitor.add_observer(observer);
    } else if (o.trace == "steps" || o.quiet) {
        monitor.add_observer(std::make_shared<golem::StepsTrace>(out, o.quiet));
    } else {
        monitor.add_observer(std::make_shared<golem::TextTrace>(out, !o.interactive, o.situation_limit));
    }
    const int status = run_monitor(monitor);
    trace.finish();
    return status;
}

int check(const RunOptions& o) {
    const golem::Domain domain = golem::Domain::load(o.domain, golem::LoadOptions{o.trusted_domain});
    print_warnings(domain);
    if (o.program)
        program_of(domain, o.program);
    else
        (void)domain.default_program();  // reads and checks the one the domain gives, if any
    if (!o.exo_file.empty()) golem::ScriptedExogenous::from_file(domain, o.exo_file);
    std::cout << domain.file().string() << ": ok: " << domain.summary() << "; "
              << (domain.native_problem() ? "regression evaluator only" : "native evaluator") << '\n';
    return kCompleted;
}

namespace {

using json = nlohmann::json;

std::string field(const json& start, const char* name, const std::string& where, const std::string& fallback = "") {
    const auto it = start.find(name);
    if (it == start.end()) return fallback;
    if (!it->is_string()) throw golem::Error(where + ": the start event's " + name + " is not a string");
    return it->get<std::string>();
}

/// The recorded run: its domain, program and options, from its start
/// event (line 1 of the trace, or wherever it stands).
struct RecordedRun {
    std::string domain;
    std::string program;
    golem::MonitorOptions options;
    std::size_t situation_limit = 0;  // traces before the field listed every situation in full
};

RecordedRun recorded_run(const json& start, const std::string& where) {
    RecordedRun run{field(start, "domain_file", where, field(start, "domain", where)), field(start, "program", where),
                    golem::detail::options_from_json(start, golem::MonitorOptions{}, where)};
    if (const auto limit = start.find("situation_limit"); limit != start.end()) {
        if (!limit->is_number_unsigned())
            throw golem::Error(where + ": the start event's situation_limit is not a number of 0 or more");
        run.situation_limit = limit->get<std::size_t>();
    }
    if (run.domain.empty() || run.program.empty())
        throw golem::Error(where + ": the start event does not say which domain and program were run");
    return run;
}

}  // namespace

int replay(const RunOptions& r) {
    const RecordedTrace trace = read_trace(r.trace_file);
    const json& start = trace.start;
    std::vector<std::string> recorded;  // every event but the start
    std::vector<std::string> exogenous;
    std::map<std::size_t, std::string> failures;  // step number -> why its action failed
    for (std::size_t i = 0; i < trace.events.size(); ++i) {
        const json& event = trace.events[i];
        const std::string& where = trace.where[i];
        const std::string kind = event["event"].get<std::string>();
        if (kind == "exogenous") {
            const auto program = event.find("program");
            if (program == event.end() || !program->is_string())
                throw golem::Error(where + ": the exogenous event's program is not a string");
            exogenous.push_back(program->get<std::string>());
        }
        if (kind == "action_failed") {
            const auto n = event.find("n");
            const auto message = event.find("message");
            if (n == event.end() || !n->is_number_unsigned() || message == event.end() || !message->is_string())
                throw golem::Error(where + ": the action_failed event needs a step number n and a message");
            failures[n->get<std::size_t>()] = message->get<std::string>();
        }
        recorded.push_back(event.dump());
    }

    const RecordedRun run = recorded_run(start, trace.start_where);
    // --domain: the recorded run against another copy of its domain (did an edit keep the run?)
    const golem::Domain domain =
        golem::Domain::load(r.domain.empty() ? run.domain : r.domain, golem::LoadOptions{r.trusted_domain});
    std::vector<golem::Program> programs;
    for (const auto& text : exogenous) programs.push_back(golem::Program::parse_exogenous(domain, text));
    golem::Monitor monitor(program_of(domain, std::optional<std::string>(run.program)), run.options);
    monitor.set_exogenous_source(std::make_shared<golem::ScriptedExogenous>(std::move(programs)));
    if (!failures.empty())  // the recorded actions that the world did not do fail again
        monitor.on_any_action([failures](const golem::ActionCall& call, std::shared_ptr<golem::ActionRun> run) {
            const auto failed = failures.find(call.step);
            if (failed == failures.end())
                run->succeed();
            else
                run->fail(failed->second);
        });
    std::ostringstream out;
    auto observer = std::make_shared<golem::JsonlTrace>(out, field(start, "domain", r.trace_file), "", run.situation_limit);
    observer->with_world(start.contains("world"));  // recorded with --world: its world states are compared too
    monitor.add_observer(observer);
    monitor.run();

    std::istringstream replayed_lines(out.str());
    std::size_t compared = 0;
    std::string line;
    while (std::getline(replayed_lines, line)) {
        const json event = json::parse(line);
        if (event.value("event", "") == "start") {
            if (start.contains("world") && event["world"] != start["world"]) {
                std::cout << "the world at the start differs\n  recorded: " << start["world"].dump()
                          << "\n  replayed: " << event["world"].dump() << '\n';
                return kNotCompleted;
            }
            continue;
        }
        if (compared == recorded.size()) break;  // the recording was cut short
        if (event.dump() != recorded[compared]) {
            std::cout << "event " << compared + 1 << " differs\n  recorded: " << recorded[compared]
                      << "\n  replayed: " << event.dump() << '\n';
            return kNotCompleted;
        }
        ++compared;
    }
    if (compared < recorded.size()) {
        std::cout << "the replay ended after " << compared << " of the " << recorded.size()
                  << " recorded events\n  next recorded: " << recorded[compared] << '\n';
        return kNotCompleted;
    }
    std::cout << "replayed " << compared << " events: all the same\n";
    return kCompleted;
}

}  // namespace golem_cli
