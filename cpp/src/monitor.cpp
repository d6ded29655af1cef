#include "golem/monitor.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <mutex>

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
    if (options.lookahead_inferences == 0 || options.lookahead_inferences > MonitorOptions::kMaxCount)
        throw UsageError("lookahead_inferences must be from 1 to " + std::to_string(MonitorOptions::kMaxCount));
    if (options.recovery_nodes > MonitorOptions::kMaxCount)
        throw UsageError("recovery_nodes must be at most " + std::to_string(MonitorOptions::kMaxCount));
    if (options.max_recovery > MonitorOptions::kMaxRecoveryLength)
        throw UsageError("max_recovery must be at most " + std::to_string(MonitorOptions::kMaxRecoveryLength));
    if (!(options.recovery_seconds >= 0 && options.recovery_seconds <= MonitorOptions::kMaxSeconds))
        throw UsageError("recovery_seconds must be a number from 0 to 1e9");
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
    return detail::Access::situation(detail::record(detail::Call("golem_initial_situation", {context}).out()), context);
}

/// The witness a step passes on, or none.
detail::In witness_input(const Term& witness) {
    return detail::Access::empty(witness) ? detail::In::atom("none") : detail::In(witness);
}

/// The stop flag of the monitor whose step this thread is running, if any.
thread_local const std::atomic<bool>* stepping_stop_flag = nullptr;

/// Marks this thread as running a step of the monitor with stop flag
/// `stop` for as long as it lives.
struct SteppingScope {
    explicit SteppingScope(const std::atomic<bool>* stop) { stepping_stop_flag = stop; }
    ~SteppingScope() { stepping_stop_flag = nullptr; }
    SteppingScope(const SteppingScope&) = delete;
    SteppingScope& operator=(const SteppingScope&) = delete;
};

/// While alive, a stop request does not interrupt this thread's Prolog
/// calls (observers write the trace whole; the next phase of the step
/// checks the request itself).  A stop signal still queued when the step
/// ends is taken here, harmlessly.
struct Uninterrupted {
    Uninterrupted() : saved(stepping_stop_flag) { stepping_stop_flag = nullptr; }
    ~Uninterrupted() { stepping_stop_flag = saved; }
    Uninterrupted(const Uninterrupted&) = delete;
    Uninterrupted& operator=(const Uninterrupted&) = delete;
    const std::atomic<bool>* saved;
};

}  // namespace

/// What a Monitor holds; private, so that the header shows the API alone.
struct Monitor::Impl {
    Impl(Monitor& self, Program program, MonitorOptions options)
        : self(self),
          initial_program(program),
          program(std::move(program)),
          options(options),
          context(make_context(this->program.domain(), this->options)),
          situation(initial_situation(context)),
          source(std::make_shared<NoExogenous>()),
          executor(std::make_shared<SimulatedExecutor>()) {}

    StepResult step();
    StepResult take_step();
    /// Tells every observer, uninterrupted.
    template <typename F>
    void notify(F&& tell) {
        const Uninterrupted writing;
        for (const auto& observer : observers) tell(*observer);
    }
    void throw_if_stopped() const {
        if (stop_requested.load()) throw Interrupted("stopped on request");
    }
    StepResult finish(Status status, std::string message, StepResult result);
    std::string stop_reason();
    Outcome outcome() const { return Outcome{status, steps, program, situation, message}; }

    Monitor& self;  // for the observers' on_start
    Program initial_program;
    Program program;
    MonitorOptions options;
    Term context;
    Situation situation;
    Term witness = detail::Access::none();  // what the next step may reuse (golem_lookahead); empty: none
    std::shared_ptr<ExogenousSource> source;
    std::shared_ptr<ActionExecutor> executor;
    std::vector<std::shared_ptr<Observer>> observers;
    Status status = Status::Running;
    std::string message;
    std::size_t steps = 0;
    bool started = false;
    std::atomic<bool> stop_requested{false};
    std::atomic<int> stepping_thread{-1};  // Prolog thread of a step in progress
    std::mutex stop_mutex;                  // guards stop_reason and the interruption
    std::string stop_reason_text;
};

Monitor::Monitor(Program program, MonitorOptions options) {
    if (program.role() != ProgramRole::Robot) throw UsageError("a monitor runs a robot program, not an exogenous one");
    impl_ = std::make_unique<Impl>(*this, std::move(program), options);
}

Monitor::~Monitor() = default;

void Monitor::set_exogenous_source(std::shared_ptr<ExogenousSource> source) {
    impl_->source = source ? std::move(source) : std::make_shared<NoExogenous>();
}

void Monitor::set_executor(std::shared_ptr<ActionExecutor> executor) {
    impl_->executor = executor ? std::move(executor) : std::make_shared<SimulatedExecutor>();
}

void Monitor::add_observer(std::shared_ptr<Observer> observer) {
    if (observer) impl_->observers.push_back(std::move(observer));
}

const Domain& Monitor::domain() const noexcept { return impl_->program.domain(); }
const MonitorOptions& Monitor::options() const noexcept { return impl_->options; }
const Program& Monitor::initial_program() const noexcept { return impl_->initial_program; }
const Program& Monitor::program() const noexcept { return impl_->program; }
const Situation& Monitor::situation() const noexcept { return impl_->situation; }
Status Monitor::status() const noexcept { return impl_->status; }
std::size_t Monitor::steps() const noexcept { return impl_->steps; }
Outcome Monitor::outcome() const { return impl_->outcome(); }

namespace {

/// The Prolog signal by which request_stop() interrupts a step in
/// progress (delivered with PL_thread_raise, handled at Prolog's next safe
/// point in the stepping thread).
constexpr int kStopSignal = SIGUSR2;

/// Runs in the stepping thread at a safe point: turns the stop request
/// into a Prolog exception that unwinds the step's search.
void interrupt_handler(int) {
    const std::atomic<bool>* stop = stepping_stop_flag;
    if (stop == nullptr || !stop->load()) return;
    term_t ex = PL_new_term_ref();
    if (PL_unify_term(ex, PL_FUNCTOR_CHARS, "error", 2, PL_FUNCTOR_CHARS, "golem_error", 2, PL_ATOM,
                      PL_new_atom("interrupted"), PL_CHARS, "stopped on request", PL_VARIABLE))
        PL_raise_exception(ex);
}

}  // namespace

namespace detail {
void install_interrupt_handler() {
    pl_sigaction_t action{};
    action.sa_cfunction = interrupt_handler;
    action.sa_flags = PLSIG_SYNC;
    PL_sigaction(kStopSignal, &action, nullptr);
}
}  // namespace detail

void Monitor::request_stop(const std::string& reason) {
    Impl& m = *impl_;
    std::lock_guard<std::mutex> lock(m.stop_mutex);
    if (m.stop_requested.load()) return;  // one request: raising again would interrupt the unwinding
    m.stop_reason_text = reason;
    m.stop_requested.store(true);
    const int thread = m.stepping_thread.load();
    if (thread > 0) PL_thread_raise(thread, kStopSignal);
}

void Monitor::assign(Program next) {
    Impl& m = *impl_;
    if (m.status == Status::Running && m.started)
        throw UsageError("Monitor::assign: the current program is still running");
    if (next.role() != ProgramRole::Robot) throw UsageError("a monitor runs a robot program, not an exogenous one");
    if (next.domain() != m.program.domain()) throw UsageError("Monitor::assign: the program is of another domain");
    m.program = std::move(next);
    m.witness = detail::Access::none();
    m.status = Status::Running;
    m.message.clear();
    m.stop_requested.store(false);
}

StepResult Monitor::Impl::finish(Status end_status, std::string end_message, StepResult result) {
    status = end_status;
    message = std::move(end_message);
    result.status = end_status;
    result.message = message;
    const Uninterrupted writing;
    const Outcome end = outcome();
    for (const auto& observer : observers) observer->on_end(end);
    return result;
}

std::string Monitor::Impl::stop_reason() {
    std::lock_guard<std::mutex> lock(stop_mutex);
    return stop_reason_text.empty() ? "stopped on request" : stop_reason_text;
}

StepResult Monitor::step() { return impl_->step(); }

StepResult Monitor::Impl::step() {
    if (status != Status::Running) return StepResult{status, std::nullopt, std::nullopt, message};
    if (stop_requested.load()) return finish(Status::Stopped, stop_reason(), {});
    if (options.max_steps != 0 && steps >= options.max_steps)
        return finish(Status::Stopped, "stopped after " + std::to_string(steps) + " steps (the step limit)", {});
    Runtime::instance();
    if (!started) {
        started = true;
        const Uninterrupted writing;
        for (const auto& observer : observers) observer->on_start(self);
    }
    SteppingScope scope(&stop_requested);
    stepping_thread.store(PL_thread_self());
    struct Done {
        std::atomic<int>& thread;
        std::mutex& mutex;
        ~Done() {
            std::lock_guard<std::mutex> lock(mutex);  // no interruption is raised after this
            thread.store(-1);
        }
    } done{stepping_thread, stop_mutex};
    try {
        return take_step();
    } catch (const Interrupted&) {
        return finish(Status::Stopped, stop_reason(), {});
    } catch (const BudgetError& e) {
        if (stop_requested.load()) return finish(Status::Stopped, stop_reason(), {});
        return finish(Status::BudgetExhausted, e.what(), {});
    } catch (const Error& e) {
        if (stop_requested.load()) return finish(Status::Stopped, stop_reason(), {});
        finish(Status::Failed, e.what(), {});
        throw;
    }
}

StepResult Monitor::Impl::take_step() {
    const Domain& domain = program.domain();
    using detail::field;
    const detail::Call stepped("golem_step", {program.term(), detail::Access::term(situation), witness_input(witness), context});
    const term_t answer = stepped.out();
    witness = detail::Access::none();
    const std::string result = detail::atom_of(field(answer, "result"));
    if (result == "final") return finish(Status::Completed, detail::text_of(field(answer, "message")), {});
    if (result == "stuck") return finish(Status::Stuck, detail::text_of(field(answer, "message")), {});

    const bool is_action = detail::atom_of(field(answer, "kind")) == "action";
    Step step{++steps,
              is_action ? StepKind::Action : StepKind::Test,
              std::nullopt,
              detail::Access::program(domain, detail::record(field(answer, "program")), ProgramRole::Robot),
              detail::Access::situation(detail::record(field(answer, "situation")), context)};
    if (is_action) step.action = detail::record(field(answer, "action"));
    const Term step_witness = detail::record(field(answer, "witness"));

    StepResult out{Status::Running, step, std::nullopt, {}};
    if (step.action) {
        const ExecutionResult done = executor->execute(*step.action, situation, step.situation);
        if (!done.ok) {
            program = step.program;
            situation = step.situation;
            notify([&](Observer& observer) { observer.on_step(step); });
            return finish(Status::Failed, "the executor could not perform " + step.action->to_string() +
                                              (done.message.empty() ? "" : ": " + done.message), out);
        }
    }
    // The step is done: a run stopped from here on ends after it.
    program = step.program;
    situation = step.situation;
    notify([&](Observer& observer) { observer.on_step(step); });

    throw_if_stopped();
    const Program exogenous = source->next(domain, step.situation, step.number);
    throw_if_stopped();
    const detail::Call occurred("golem_exogenous_occurrence",
                                {exogenous.term(), detail::Access::term(step.situation), context});
    const Term occurrence = detail::record(occurred.out());
    if (occurrence.name() == "occurred")  // the disturbance is done too: the world is where it led
        situation = detail::Access::situation(occurrence.arguments().at(0), context);
    throw_if_stopped();
    const detail::Call monitored("golem_monitor", {exogenous.term(), detail::In(occurrence), step.program.term(),
                                                   detail::Access::term(step.situation), detail::In(step_witness),
                                                   context});
    const term_t report_dict = monitored.out();
    const std::string outcome_name = detail::atom_of(field(report_dict, "outcome"));
    const auto parsed_outcome = from_string<ExogenousOutcome>(outcome_name);
    if (!parsed_outcome) throw PrologError("internal error: unknown monitor outcome " + outcome_name);
    const ExogenousOutcome outcome = *parsed_outcome;
    ExogenousReport report{exogenous,
                           outcome,
                           detail::records(field(report_dict, "actions")),
                           detail::records(field(report_dict, "plan")),
                           detail::Access::program(domain, detail::record(field(report_dict, "program")), ProgramRole::Robot),
                           detail::Access::situation(detail::record(field(report_dict, "situation")), context),
                           detail::atom_of(field(report_dict, "shortest")) == "true",
                           detail::text_of(field(report_dict, "reason"))};
    witness = detail::record(field(report_dict, "witness"));
    program = report.next_program;
    situation = report.next_situation;
    out.exogenous = report;

    notify([&](Observer& observer) { observer.on_exogenous(step, report); });
    if (outcome == ExogenousOutcome::Recovered) notify([&](Observer& observer) { observer.on_recovery(step, report); });
    if (outcome == ExogenousOutcome::Unrecoverable)
        return finish(detail::atom_of(field(report_dict, "budget")) == "none" ? Status::Unrecoverable
                                                                                : Status::BudgetExhausted,
                      detail::text_of(field(report_dict, "message")), out);
    return out;
}

Outcome Monitor::run() {
    while (step().status == Status::Running) {
    }
    return outcome();
}

}  // namespace golem
