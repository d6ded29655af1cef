#include "golem/monitor.hpp"

#include <csignal>

#include "golem/error.hpp"
#include "golem/runtime.hpp"
#include "prolog.hpp"

namespace golem {

namespace {

Term make_context(const Domain& domain, const MonitorOptions& options) {
    Runtime::instance();
    if (options.evaluator == Evaluator::Native && domain.native_problem())
        throw UsageError("the native evaluator cannot run " + domain.file().string() + ": " + *domain.native_problem() +
                         " (use the regression evaluator)");
    detail::Frame frame;
    detail::Args a(2);
    // [domain(M), mode(Mode), evaluator(E), max_recovery(N)]
    term_t list = a[0];
    PL_put_nil(list);
    auto cons_option = [&](const char* name, term_t value) {
        term_t option = PL_new_term_ref();
        if (!PL_cons_functor(option, PL_new_functor(PL_new_atom(name), 1), value) || !PL_cons_list(list, option, list))
            throw PrologError("cannot build monitor options");
    };
    auto integer_option = [&](const char* name, std::size_t n) {
        term_t v = PL_new_term_ref();
        if (!PL_put_int64(v, static_cast<int64_t>(n))) throw PrologError("cannot build monitor options");
        cons_option(name, v);
    };
    auto atom_option = [&](const char* name, const char* atom) {
        term_t v = PL_new_term_ref();
        detail::put_atom(v, atom);
        cons_option(name, v);
    };
    integer_option("max_recovery", options.max_recovery);
    integer_option("recovery_nodes", options.recovery_nodes);
    if (options.lookahead_inferences == 0) throw UsageError("lookahead_inferences must be positive");
    integer_option("lookahead_inferences", options.lookahead_inferences);
    {
        term_t v = PL_new_term_ref();
        if (options.recovery_seconds < 0 || !PL_put_float(v, options.recovery_seconds))
            throw UsageError("recovery_seconds must be 0 or more");
        cons_option("recovery_seconds", v);
    }
    atom_option("recovery", options.recovery == Recovery::Fast        ? "fast"
                            : options.recovery == Recovery::Reference ? "reference"
                                                                      : "undo_first");
    atom_option("lookahead", options.lookahead == Lookahead::Complete ? "complete" : "reference");
    term_t value = PL_new_term_ref();
    value = PL_new_term_ref();
    detail::put_atom(value, to_string(options.evaluator));
    cons_option("evaluator", value);
    value = PL_new_term_ref();
    detail::put_atom(value, to_string(options.mode));
    cons_option("mode", value);
    value = PL_new_term_ref();
    detail::put_atom(value, domain.module());
    cons_option("domain", value);
    static predicate_t make = detail::predicate("golem_embedding", "golem_make_context", 2);
    detail::call_det(make, a.base(), "making a monitor context");
    return detail::record(a[1]);
}

Situation initial_situation(const Term& context) {
    detail::Frame frame;
    detail::Args a(2);
    detail::put_term(a[0], context);
    static predicate_t s0 = detail::predicate("golem_embedding", "golem_initial_situation", 2);
    detail::call_det(s0, a.base(), "finding the initial situation");
    return Situation(detail::record(a[1]), context);
}

bool functor_is(term_t t, const char* name, int arity) {
    atom_t a = 0;
    size_t n = 0;
    return PL_get_name_arity(t, &a, &n) && n == static_cast<size_t>(arity) && std::string(PL_atom_chars(a)) == name;
}

term_t arg(int index, term_t t) {
    term_t a = PL_new_term_ref();
    _PL_get_arg(static_cast<size_t>(index), t, a);
    return a;
}

std::vector<Term> record_list(term_t list) {
    std::vector<Term> terms;
    detail::for_each_element(list, [&](term_t element) { terms.push_back(detail::record(element)); });
    return terms;
}

ExogenousOutcome outcome_of(term_t outcome) {
    if (functor_is(outcome, "no_exogenous", 0)) return ExogenousOutcome::None;
    if (functor_is(outcome, "irrelevant", 1)) return ExogenousOutcome::Irrelevant;
    if (functor_is(outcome, "recovered", 4)) return ExogenousOutcome::Recovered;
    if (functor_is(outcome, "unrecoverable", 2)) return ExogenousOutcome::Unrecoverable;
    if (functor_is(outcome, "impossible", 1)) return ExogenousOutcome::Impossible;
    throw PrologError("internal error: unknown monitor outcome " + detail::writeq(outcome));
}

/// Why a recovery found no plan: bound(N) or budget(nodes|seconds, Limit).
std::string unrecoverable_reason(term_t why) {
    if (functor_is(why, "bound", 1))
        return "no recovery plan of at most " + detail::writeq(arg(1, why)) + " actions repairs it";
    if (functor_is(why, "budget", 2)) {
        const std::string which = detail::writeq(arg(1, why));
        const std::string limit = detail::writeq(arg(2, why));
        return "the recovery search stopped at its " +
               (which == "nodes" ? "node budget of " + limit + " situations tested" : "time budget of " + limit + " s") +
               " before finding a plan";
    }
    return "no recovery plan was found (" + detail::writeq(why) + ")";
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

/// The witness a step passes on, or none.
void put_witness(term_t t, const Term& witness) {
    if (witness.record())
        detail::put_term(t, witness);
    else
        detail::put_atom(t, "none");
}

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
    detail::Frame frame;
    detail::Args step_args(6);
    detail::put_term(step_args[0], program_.term());
    detail::put_term(step_args[1], situation_.term());
    put_witness(step_args[2], witness_);
    detail::put_term(step_args[5], context_);
    static predicate_t trans = detail::predicate("golem_embedding", "golem_step", 6);
    detail::call_det(trans, step_args.base(), "a program step");
    const term_t result = step_args[3];
    const Term step_witness = detail::record(step_args[4]);
    witness_ = Term();

    if (functor_is(result, "final", 0)) return finish(Status::Completed, "the program terminated", {});
    if (functor_is(result, "stuck", 0)) {
        return finish(Status::Stuck,
                      options_.mode == Mode::Cautious
                          ? "no step of the program leads to a terminating execution"
                          : "no step of the program is possible (the brave interpreter reached a dead end)",
                      {});
    }

    // step(Kind, Prog1, S1)
    const term_t kind = arg(1, result);
    Step step{++steps_,
              functor_is(kind, "test", 0) ? StepKind::Test : StepKind::Action,
              std::nullopt,
              Program(domain, detail::record(arg(2, result)), ProgramRole::Robot),
              Situation(detail::record(arg(3, result)), context_)};
    if (step.kind == StepKind::Action) step.action = detail::record(arg(1, kind));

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
    detail::Args monitor_args(7);
    detail::put_term(monitor_args[0], exogenous.term());
    detail::put_term(monitor_args[1], step.program.term());
    detail::put_term(monitor_args[2], step.situation.term());
    put_witness(monitor_args[3], step_witness);
    detail::put_term(monitor_args[6], context_);
    static predicate_t monitor = detail::predicate("golem_embedding", "golem_monitor", 7);
    detail::call_det(monitor, monitor_args.base(), "the monitor");
    // monitored(Outcome, Prog1, S1, ExoActions)
    const term_t monitored = monitor_args[4];
    witness_ = detail::record(monitor_args[5]);
    const term_t outcome_term = arg(1, monitored);
    const ExogenousOutcome outcome = outcome_of(outcome_term);

    ExogenousReport report{exogenous, outcome, record_list(arg(4, monitored)), {}, step.program, step.situation, true, {}};
    if (outcome == ExogenousOutcome::Recovered) {
        report.plan = record_list(arg(2, outcome_term));
        report.shortest = functor_is(arg(4, outcome_term), "true", 0);
    }
    if (outcome == ExogenousOutcome::Impossible) report.reason = detail::text_of(arg(1, outcome_term));
    if (outcome == ExogenousOutcome::Unrecoverable) {
        report.next_situation = Situation(detail::record(arg(1, outcome_term)), context_);
        report.reason = unrecoverable_reason(arg(2, outcome_term));
    } else {
        report.next_program = Program(domain, detail::record(arg(2, monitored)), ProgramRole::Robot);
        report.next_situation = Situation(detail::record(arg(3, monitored)), context_);
    }
    program_ = report.next_program;
    situation_ = report.next_situation;
    out.exogenous = report;

    for (const auto& observer : observers_) observer->on_exogenous(step, report);
    if (outcome == ExogenousOutcome::Recovered)
        for (const auto& observer : observers_) observer->on_recovery(step, report);
    if (outcome == ExogenousOutcome::Unrecoverable) {
        return finish(Status::Unrecoverable,
                      "after the exogenous program " + exogenous.to_string() +
                          " the program can no longer terminate, and " + report.reason,
                      out);
    }
    return out;
}

Outcome Monitor::run() {
    while (step().status == Status::Running) {
    }
    return outcome();
}

}  // namespace golem
