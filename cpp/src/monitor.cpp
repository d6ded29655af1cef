#include "golem/monitor.hpp"

#include <algorithm>
#include <csignal>

#include "golem/error.hpp"
#include "golem/runtime.hpp"
#include "prolog.hpp"

namespace golem {

namespace {

/// The Prolog context's name for a recovery (golem_context/2 writes
/// undo_first for undo-first).
std::string context_name(Recovery recovery) {
    std::string name = to_string(recovery);
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

Term make_context(const Domain& domain, const MonitorOptions& options) {
    if (options.evaluator == Evaluator::Native && domain.native_problem())
        throw UsageError("the native evaluator cannot run " + domain.file().string() + ": " + *domain.native_problem() +
                         " (use the regression evaluator)");
    if (options.lookahead_inferences == 0) throw UsageError("lookahead_inferences must be positive");
    if (options.recovery_seconds < 0) throw UsageError("recovery_seconds must be 0 or more");
    using detail::In;
    const detail::Call make(
        "golem_make_context",
        {In::options({{"domain", In::atom(domain.module())},
                      {"mode", In::atom(to_string(options.mode))},
                      {"evaluator", In::atom(to_string(options.evaluator))},
                      {"recovery", In::atom(context_name(options.recovery))},
                      {"lookahead", In::atom(to_string(options.lookahead))},
                      {"max_recovery", In::integer(static_cast<long long>(options.max_recovery))},
                      {"recovery_nodes", In::integer(static_cast<long long>(options.recovery_nodes))},
                      {"recovery_seconds", In::real(options.recovery_seconds)},
                      {"lookahead_inferences", In::integer(static_cast<long long>(options.lookahead_inferences))}})});
    return detail::record(make.out());
}

Situation initial_situation(const Term& context) {
    return Situation(detail::record(detail::Call("golem_initial_situation", {context}).out()), context);
}

/// The witness a step passes on, or none.
detail::In witness_input(const Term& witness) {
    return witness.record() ? detail::In(witness) : detail::In::atom("none");
}

}  // namespace

Monitor::Monitor(Program program, MonitorOptions options)
    : initial_program_(program),
      program_(std::move(program)),
      options_(options),
      context_(make_context(program_.domain(), options_)),
      situation_(initial_situation(context_)),
      source_(std::make_shared<NoExogenous>()),
      executor_(std::make_shared<SimulatedExecutor>()) {
    if (program_.role() != ProgramRole::Robot) throw UsageError("a monitor runs a robot program, not an exogenous one");
}

Monitor::~Monitor() = default;

void Monitor::set_exogenous_source(std::shared_ptr<ExogenousSource> source) {
    source_ = source ? std::move(source) : std::make_shared<NoExogenous>();
}

void Monitor::set_executor(std::shared_ptr<ActionExecutor> executor) {
    executor_ = executor ? std::move(executor) : std::make_shared<SimulatedExecutor>();
}

void Monitor::add_observer(std::shared_ptr<Observer> observer) {
    if (observer) observers_.push_back(std::move(observer));
}

namespace {

/// The Prolog signal by which request_stop() interrupts a step in
/// progress (delivered with PL_thread_raise, handled at Prolog's next safe
/// point in the stepping thread).
constexpr int kStopSignal = SIGUSR2;

/// The monitor whose step this thread is running, if any.
thread_local Monitor* stepping_monitor = nullptr;

/// Marks this thread as running a step of `m` for as long as it lives.
struct SteppingScope {
    explicit SteppingScope(Monitor* m) { stepping_monitor = m; }
    ~SteppingScope() { stepping_monitor = nullptr; }
    SteppingScope(const SteppingScope&) = delete;
    SteppingScope& operator=(const SteppingScope&) = delete;
};

}  // namespace

/// Runs in the stepping thread at a safe point: turns the stop request
/// into a Prolog exception that unwinds the step's search.
void interrupt_handler(int) {
    Monitor* m = stepping_monitor;
    if (m == nullptr || !m->stop_requested_.load()) return;
    term_t ex = PL_new_term_ref();
    if (PL_unify_term(ex, PL_FUNCTOR_CHARS, "error", 2, PL_FUNCTOR_CHARS, "golem_error", 2, PL_ATOM,
                      PL_new_atom("interrupted"), PL_CHARS, "stopped on request", PL_VARIABLE))
        PL_raise_exception(ex);
}

namespace detail {
void install_interrupt_handler() {
    pl_sigaction_t action{};
    action.sa_cfunction = interrupt_handler;
    action.sa_flags = PLSIG_SYNC;
    PL_sigaction(kStopSignal, &action, nullptr);
}
}  // namespace detail

void Monitor::request_stop(const std::string& reason) {
    std::lock_guard<std::mutex> lock(stop_mutex_);
    stop_reason_ = reason;
    stop_requested_.store(true);
    const int thread = stepping_thread_.load();
    if (thread > 0) PL_thread_raise(thread, kStopSignal);
}

void Monitor::assign(Program next) {
    if (status_ == Status::Running && started_)
        throw UsageError("Monitor::assign: the current program is still running");
    if (next.role() != ProgramRole::Robot) throw UsageError("a monitor runs a robot program, not an exogenous one");
    if (next.domain() != program_.domain()) throw UsageError("Monitor::assign: the program is of another domain");
    program_ = std::move(next);
    witness_ = Term();
    status_ = Status::Running;
    message_.clear();
    stop_requested_.store(false);
}

Outcome Monitor::outcome() const { return Outcome{status_, steps_, program_, situation_, message_}; }

StepResult Monitor::finish(Status status, std::string message, StepResult result) {
    status_ = status;
    message_ = std::move(message);
    result.status = status;
    result.message = message_;
    const Outcome end = outcome();
    for (const auto& observer : observers_) observer->on_end(end);
    return result;
}

std::string Monitor::stop_reason() {
    std::lock_guard<std::mutex> lock(stop_mutex_);
    return stop_reason_.empty() ? "stopped on request" : stop_reason_;
}

StepResult Monitor::step() {
    if (status_ != Status::Running) return StepResult{status_, std::nullopt, std::nullopt, message_};
    if (stop_requested_.load()) return finish(Status::Stopped, stop_reason(), {});
    Runtime::instance();
    if (!started_) {
        started_ = true;
        for (const auto& observer : observers_) observer->on_start(*this);
    }
    SteppingScope scope(this);
    stepping_thread_.store(PL_thread_self());
    struct Done {
        std::atomic<int>& thread;
        std::mutex& mutex;
        ~Done() {
            std::lock_guard<std::mutex> lock(mutex);  // no interruption is raised after this
            thread.store(-1);
        }
    } done{stepping_thread_, stop_mutex_};
    try {
        return take_step();
    } catch (const Interrupted&) {
        return finish(Status::Stopped, stop_reason(), {});
    } catch (const Error& e) {
        if (stop_requested_.load()) return finish(Status::Stopped, stop_reason(), {});
        finish(Status::Failed, e.what(), {});
        throw;
    }
}

StepResult Monitor::take_step() {
    const Domain& domain = program_.domain();
    using detail::field;
    const detail::Call stepped("golem_step", {program_.term(), situation_.term(), witness_input(witness_), context_});
    const term_t answer = stepped.out();
    witness_ = Term();
    const std::string result = detail::atom_of(field(answer, "result"));
    if (result == "final") return finish(Status::Completed, detail::text_of(field(answer, "message")), {});
    if (result == "stuck") return finish(Status::Stuck, detail::text_of(field(answer, "message")), {});

    const bool is_action = detail::atom_of(field(answer, "kind")) == "action";
    Step step{++steps_,
              is_action ? StepKind::Action : StepKind::Test,
              std::nullopt,
              Program(domain, detail::record(field(answer, "program")), ProgramRole::Robot),
              Situation(detail::record(field(answer, "situation")), context_)};
    if (is_action) step.action = detail::record(field(answer, "action"));
    const Term step_witness = detail::record(field(answer, "witness"));

    StepResult out{Status::Running, step, std::nullopt, {}};
    if (step.action) {
        const ExecutionResult done = executor_->execute(*step.action, situation_, step.situation);
        if (!done.ok) {
            program_ = step.program;
            situation_ = step.situation;
            for (const auto& observer : observers_) observer->on_step(step);
            return finish(Status::Failed, "the executor could not perform " + step.action->to_string() +
                                              (done.message.empty() ? "" : ": " + done.message), out);
        }
    }
    for (const auto& observer : observers_) observer->on_step(step);

    const Program exogenous = source_->next(domain, step.situation, step.number);
    const detail::Call monitored("golem_monitor", {exogenous.term(), step.program.term(), step.situation.term(),
                                                   detail::In(step_witness), context_});
    const term_t report_dict = monitored.out();
    const std::string outcome_name = detail::atom_of(field(report_dict, "outcome"));
    const auto parsed_outcome = from_string<ExogenousOutcome>(outcome_name);
    if (!parsed_outcome) throw PrologError("internal error: unknown monitor outcome " + outcome_name);
    const ExogenousOutcome outcome = *parsed_outcome;
    ExogenousReport report{exogenous,
                           outcome,
                           detail::records(field(report_dict, "actions")),
                           detail::records(field(report_dict, "plan")),
                           Program(domain, detail::record(field(report_dict, "program")), ProgramRole::Robot),
                           Situation(detail::record(field(report_dict, "situation")), context_),
                           detail::atom_of(field(report_dict, "shortest")) == "true",
                           detail::text_of(field(report_dict, "reason"))};
    witness_ = detail::record(field(report_dict, "witness"));
    program_ = report.next_program;
    situation_ = report.next_situation;
    out.exogenous = report;

    for (const auto& observer : observers_) observer->on_exogenous(step, report);
    if (outcome == ExogenousOutcome::Recovered)
        for (const auto& observer : observers_) observer->on_recovery(step, report);
    if (outcome == ExogenousOutcome::Unrecoverable)
        return finish(Status::Unrecoverable, detail::text_of(field(report_dict, "message")), out);
    return out;
}

Outcome Monitor::run() {
    while (step().status == Status::Running) {
    }
    return outcome();
}

}  // namespace golem
