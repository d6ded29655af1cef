#include "golem/monitor.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <utility>

#include "golem/error.hpp"
#include "golem/runtime.hpp"
#include "native/store.hpp"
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

Term detail::monitor_context(const Domain& domain, const MonitorOptions& options) {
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

/// What a Monitor holds; private, so that the header shows the API alone.
struct Monitor::Impl {
    Impl(Monitor& self, Program program, MonitorOptions options)
        : self(self),
          initial_program(program),
          program(std::move(program)),
          options(options),
          context(detail::monitor_context(this->program.domain(), this->options)),
          situation(initial_situation(context)),
          source(std::make_shared<NoExogenous>()),
          executor(std::make_shared<SimulatedExecutor>()) {}

    StepResult step();
    StepResult take_step();
    /// Every primitive action has a handler and every handler an action
    /// (when handlers are used); throws UsageError naming what is missing.
    void check_handlers() const;
    /// How the step's action went in the world.
    struct Performed {
        ActionStatus status = ActionStatus::Succeeded;
        std::string message;
        std::optional<Program> instead;
    };
    Performed perform(const Step& step, const Situation& before);
    Performed perform_with_handler(const Step& step, const Situation& before);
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
    bool executor_set = false;
    struct Handler {
        ActionHandler handler;
        ActionOptions options;
    };
    std::map<std::pair<std::string, std::size_t>, Handler> handlers;  // by name and arity
    std::optional<Handler> fallback;
    std::shared_ptr<ActionRun> current_action;  // under stop_mutex: what request_stop() cancels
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
    impl_->executor_set = executor != nullptr;
    impl_->executor = executor ? std::move(executor) : std::make_shared<SimulatedExecutor>();
}

void Monitor::on_action(const std::string& name, std::size_t arity, ActionHandler handler, ActionOptions options) {
    if (!handler) throw UsageError("Monitor::on_action: the handler of " + name + "/" + std::to_string(arity) + " is empty");
    if (!(options.timeout_seconds >= 0 && options.timeout_seconds <= MonitorOptions::kMaxSeconds))
        throw UsageError("an action's timeout must be a number of seconds from 0 to 1e9");
    impl_->handlers[{name, arity}] = Impl::Handler{std::move(handler), options};
}

void Monitor::on_any_action(ActionHandler handler, ActionOptions options) {
    if (!handler) throw UsageError("Monitor::on_any_action: the handler is empty");
    if (!(options.timeout_seconds >= 0 && options.timeout_seconds <= MonitorOptions::kMaxSeconds))
        throw UsageError("an action's timeout must be a number of seconds from 0 to 1e9");
    impl_->fallback = Impl::Handler{std::move(handler), options};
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
    std::shared_ptr<ActionRun> action;
    {
        std::lock_guard<std::mutex> lock(m.stop_mutex);
        if (m.stop_requested.load()) return;  // one request: raising again would interrupt the unwinding
        m.stop_reason_text = reason;
        m.stop_requested.store(true);
        const int thread = m.stepping_thread.load();
        if (thread > 0) PL_thread_raise(thread, kStopSignal);
        action = m.current_action;
    }
    if (action) action->cancel();  // outside the lock (its callbacks are the application's); wakes the wait
    m.source->interrupt();         // a source waiting for a sensor's report returns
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
        check_handlers();
        started = true;
        const Uninterrupted writing;
        for (const auto& observer : observers) observer->on_start(self);
    }
    SteppingScope scope(&stop_requested);
    const native::ProgressScope progress(  // a long search tells the observers how far it has got
        [this](const SearchProgress& p) { notify([&](Observer& observer) { observer.on_search_progress(p); }); });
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
    // The world the monitor looks at next: after the step, or, when the
    // world did not do the step's action, still where it was.
    Situation at = step.situation;
    std::optional<Program> instead;
    if (step.action) {
        const Situation before = situation;
        Performed done = perform(step, before);
        if (done.status == ActionStatus::Aborted) {
            program = step.program;
            situation = step.situation;
            notify([&](Observer& observer) { observer.on_step(step); });
            return finish(Status::Failed, "the executor could not perform " + step.action->to_string() +
                                              (done.message.empty() ? "" : ": " + done.message), out);
        }
        if (done.status == ActionStatus::Failed) {
            if (done.instead && (done.instead->domain() != domain || done.instead->role() != ProgramRole::Exogenous))
                throw UsageError("what happened instead of " + step.action->to_string() +
                                 " must be an exogenous program of the monitor's domain");
            at = before;
            instead = std::move(done.instead);
            out.failure = ActionFailure{*step.action, done.message};
        }
    }
    // The step is done: a run stopped from here on ends after it.
    program = step.program;
    situation = at;
    notify([&](Observer& observer) { observer.on_step(step); });
    if (out.failure) notify([&](Observer& observer) { observer.on_action_failed(step, *out.failure); });

    throw_if_stopped();
    Program exogenous = source->next(domain, at, step.number);
    if (instead) exogenous = Program::sequence(domain, {*instead, exogenous});
    throw_if_stopped();
    // After a failure the program was advanced past an action the world
    // did not do: the monitor asks Relevant even when nothing else happened.
    const detail::Call occurred(out.failure ? "golem_failure_occurrence" : "golem_exogenous_occurrence",
                                {exogenous.term(), detail::Access::term(at), context});
    const Term occurrence = detail::record(occurred.out());
    if (occurrence.name() == "occurred")  // the disturbance is done too: the world is where it led
        situation = detail::Access::situation(occurrence.arguments().at(0), context);
    throw_if_stopped();
    const detail::Call monitored("golem_monitor",
                                 {exogenous.term(), detail::In(occurrence), step.program.term(),
                                  detail::Access::term(at),
                                  out.failure ? detail::In::atom("none") : detail::In(step_witness), context});
    const term_t report_dict = monitored.out();
    const std::string outcome_name = detail::atom_of(field(report_dict, "outcome"));
    const auto parsed_outcome = from_string<ExogenousOutcome>(outcome_name);
    if (!parsed_outcome) throw PrologError("internal error: unknown monitor outcome " + outcome_name);
    const ExogenousOutcome outcome = *parsed_outcome;
    // When nothing happened the report gives back the configuration and
    // witness it was given (golem_monitor/7): they are not copied again.
    const bool nothing_happened = outcome == ExogenousOutcome::None && !out.failure;
    ExogenousReport report{
        exogenous,
        outcome,
        detail::records(field(report_dict, "actions")),
        detail::records(field(report_dict, "plan")),
        nothing_happened ? step.program
                         : detail::Access::program(domain, detail::record(field(report_dict, "program")), ProgramRole::Robot),
        nothing_happened ? at : detail::Access::situation(detail::record(field(report_dict, "situation")), context),
        detail::atom_of(field(report_dict, "shortest")) == "true",
        detail::text_of(field(report_dict, "reason"))};
    witness = nothing_happened ? step_witness : detail::record(field(report_dict, "witness"));
    program = report.next_program;
    situation = report.next_situation;
    out.exogenous = report;

    notify([&](Observer& observer) { observer.on_exogenous(step, report); });
    if (outcome == ExogenousOutcome::Recovered) notify([&](Observer& observer) { observer.on_recovery(step, report); });
    if (outcome == ExogenousOutcome::Unrecoverable) {
        std::string why = detail::text_of(field(report_dict, "message"));
        if (out.failure)
            why = "the world did not do " + out.failure->action.to_string() +
                  (out.failure->message.empty() ? "" : " (" + out.failure->message + ")") + "; " + why;
        return finish(detail::atom_of(field(report_dict, "budget")) == "none" ? Status::Unrecoverable
                                                                                : Status::BudgetExhausted,
                      why, out);
    }
    return out;
}

void Monitor::Impl::check_handlers() const {
    if (handlers.empty() && !fallback) return;
    if (executor_set) throw UsageError("the monitor has both an executor and action handlers: use one of them");
    const detail::Call names("golem_action_names", {detail::In::atom(program.domain().module())});
    std::set<std::pair<std::string, std::size_t>> declared;
    for (const Term& pair : detail::records(names.out())) {
        const auto parts = pair.arguments();
        declared.emplace(parts.at(0).name(), static_cast<std::size_t>(parts.at(1).integer().value_or(0)));
    }
    std::string unknown, missing;
    for (const auto& [key, handler] : handlers)
        if (declared.count(key) == 0) unknown += (unknown.empty() ? "" : ", ") + key.first + "/" + std::to_string(key.second);
    if (!unknown.empty())
        throw UsageError("there are handlers for actions the domain does not declare as primitive actions: " + unknown);
    if (fallback) return;
    for (const auto& key : declared)
        if (handlers.count(key) == 0) missing += (missing.empty() ? "" : ", ") + key.first + "/" + std::to_string(key.second);
    if (!missing.empty())
        throw UsageError("no handler for the primitive actions " + missing +
                         " (Monitor::on_action for each, or on_any_action for the rest)");
}

Monitor::Impl::Performed Monitor::Impl::perform(const Step& step, const Situation& before) {
    if (!handlers.empty() || fallback) return perform_with_handler(step, before);
    ExecutionResult done = executor->execute(*step.action, before, step.situation);
    if (done.ok) return {};
    return {done.disturbance ? ActionStatus::Failed : ActionStatus::Aborted, std::move(done.message),
            std::move(done.instead)};
}

Monitor::Impl::Performed Monitor::Impl::perform_with_handler(const Step& step, const Situation& before) {
    const Term& action = *step.action;
    const auto own = handlers.find({action.name(), action.arity()});
    const Handler* handler = own != handlers.end() ? &own->second : fallback ? &*fallback : nullptr;
    if (handler == nullptr)  // an action reached through a pi variable (an exogenous one)
        return {ActionStatus::Aborted, "no handler for " + action.name() + "/" + std::to_string(action.arity()), {}};
    auto run = std::make_shared<ActionRun>();
    {
        std::lock_guard<std::mutex> lock(stop_mutex);
        current_action = run;
    }
    struct Clear {
        Impl& m;
        ~Clear() {
            std::lock_guard<std::mutex> lock(m.stop_mutex);
            m.current_action.reset();
        }
    } clear{*this};
    if (stop_requested.load()) run->cancel();
    const ActionCall call{action, action.name(), action.arguments(), step.number, before, step.situation};
    try {
        handler->handler(call, run);
    } catch (const std::exception& e) {
        run->abort(std::string("its handler threw: ") + e.what());
    }
    std::optional<std::chrono::steady_clock::time_point> deadline;
    if (handler->options.timeout_seconds > 0)
        deadline = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(handler->options.timeout_seconds));
    const ActionStatus status = run->wait_until(deadline);
    if (stop_requested.load() && status == ActionStatus::Running) throw Interrupted("stopped on request");
    if (status == ActionStatus::Running) {
        run->cancel();
        std::ostringstream why;
        why << "it did not finish within its timeout of " << handler->options.timeout_seconds << " s";
        return {ActionStatus::Failed, why.str(), {}};
    }
    return {status, run->message(), run->instead()};
}

Outcome Monitor::run() {
    while (step().status == Status::Running) {
    }
    return outcome();
}

}  // namespace golem
