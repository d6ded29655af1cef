// One monitored execution of a Golog program: the paper's onlineEM,
// stepped from C++ (Sections 4.1 and 4.2).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <optional>
#include <vector>

#include "golem/action.hpp"
#include "golem/domain.hpp"
#include "golem/executor.hpp"
#include "golem/exogenous.hpp"
#include "golem/observer.hpp"
#include "golem/program.hpp"
#include "golem/situation.hpp"
#include "golem/step.hpp"

namespace golem {

/// How a monitor interprets and repairs its program.  Monitor's
/// constructor throws UsageError naming a field outside its range.
struct MonitorOptions {
    static constexpr std::size_t kMaxRecoveryLength = 100;          ///< most max_recovery
    static constexpr std::size_t kMaxCount = std::size_t{1} << 50;  ///< most recovery_nodes, lookahead_inferences
    static constexpr double kMaxSeconds = 1e9;                       ///< most recovery_seconds (finite)

    Mode mode = Mode::Cautious;                ///< the paper's Section 5 uses cautious
    Evaluator evaluator = Evaluator::Native;   ///< see Domain::native_problem()
    std::size_t max_recovery = 3;              ///< longest recovery plan tried
    Recovery recovery = Recovery::Fast;
    Lookahead lookahead = Lookahead::Complete;
    std::size_t recovery_nodes = 1000000;      ///< most situations one recovery tests (or configurations one
                                               ///< complete termination check visits) (0: no limit)
    std::size_t lookahead_inferences = 5000000;  ///< Prolog inferences the paper's depth-first
                                                 ///< lookahead may use before the complete check takes over
    double recovery_seconds = 0;               ///< most seconds one recovery takes (0: no limit)
    std::size_t max_steps = 0;                 ///< the run stops (Status::Stopped) after this many steps
                                               ///< (0: no limit); ends a program that never terminates
};

/// One monitored execution of a program from s0.
///
/// Each step() is one TransEM step: a Trans step of the on-line
/// interpreter (cautious: only a step after which the rest still
/// terminates off-line), the executor performing it, the exogenous
/// source saying what happened meanwhile, and the monitor checking
/// whether it matters and recovering if it does.
///
/// Threads: step(), run() and the setters are called from one thread at
/// a time (the stepping thread); observers, action handlers and the
/// exogenous source's next() run on it.  request_stop() may be called
/// from any thread, as may ActionRun's reports and QueueExogenous::push().
/// Several monitors may run on different threads.
class Monitor {
public:
    Monitor(Program program, MonitorOptions options = {});
    ~Monitor();
    Monitor(const Monitor&) = delete;
    Monitor& operator=(const Monitor&) = delete;

    void set_exogenous_source(std::shared_ptr<ExogenousSource> source);
    /// One executor for every action (the default simulates).  Use either
    /// an executor or handlers (on_action), not both.
    void set_executor(std::shared_ptr<ActionExecutor> executor);
    void add_observer(std::shared_ptr<Observer> observer);

    /// Registers the handler of the primitive action `name`/`arity`, as
    /// BehaviorTree.CPP registers node types: go/1 gets every go(P).  When
    /// the run starts, every primitive action of the domain must have a
    /// handler (or the fallback), and every handler an action; otherwise
    /// step() throws UsageError naming them.  Register before the first
    /// step.  A handler runs on the stepping thread; the action it starts
    /// may report from any thread (ActionRun).
    void on_action(const std::string& name, std::size_t arity, ActionHandler handler, ActionOptions options = {});
    /// The handler of every action that has none of its own.
    void on_any_action(ActionHandler handler, ActionOptions options = {});

    /// One TransEM step.  When the run has already ended, returns its
    /// final status without doing anything.
    StepResult step();
    /// Steps until the program is final, stuck, unrecoverable, failed or
    /// stopped.
    Outcome run();
    /// Gives the robot its next program, to run from the situation it is
    /// in now (a robot doing one task after another keeps its history).
    /// Only between runs: throws UsageError while the status is Running.
    void assign(Program next);

    /// Asks the run to stop, from any thread: a step in progress is
    /// interrupted (even inside a long search; an action in progress is
    /// cancelled, and the run ends in the situation before it) and ends
    /// the run with status Stopped; otherwise the next step does not begin.
    /// `reason` becomes the outcome's message.
    void request_stop(const std::string& reason = "stopped on request");

    const Domain& domain() const noexcept;
    const MonitorOptions& options() const noexcept;
    /// The program given to the constructor.
    const Program& initial_program() const noexcept;
    /// The program that remains.
    const Program& program() const noexcept;
    /// The situation the robot believes it is in.
    const Situation& situation() const noexcept;
    Status status() const noexcept;
    std::size_t steps() const noexcept;
    /// The outcome so far (status Running while the run goes on).
    Outcome outcome() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace golem
