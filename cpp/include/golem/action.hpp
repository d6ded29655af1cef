// The robot's actions in the world: typed handlers, one per action name
// and arity, and actions that take time, fail, or are cancelled.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "golem/program.hpp"
#include "golem/situation.hpp"
#include "golem/step.hpp"
#include "golem/term.hpp"

namespace golem {

/// One primitive action the robot committed to, as its handler gets it.
struct ActionCall {
    Term action;              ///< the whole action, e.g. go(o4)
    std::string name;         ///< its name: "go"
    std::vector<Term> args;   ///< its arguments, in order (Term's accessors decode them)
    std::size_t step = 0;     ///< the number of the step that does it
    Situation before;         ///< where the robot's model is before it
    Situation after;          ///< where the model is once it is done
};

/// Where an action in progress stands.
enum class ActionStatus {
    Running,    ///< not reported yet
    Succeeded,  ///< the world did the action
    Failed,     ///< the world did not do it: a disturbance the monitor handles
    Aborted     ///< something went wrong that ends the run (status Failed)
};

/// "running", "succeeded", "failed", "aborted" (from_string<ActionStatus>
/// reads them back).
const char* to_string(ActionStatus status) noexcept;

/// An action in progress, shared by its handler and the monitor.
///
/// The handler, or any thread it hands the work to, reports once how the
/// action ended: succeed(), fail() or abort(); later reports are ignored.
/// The monitor waits for the report on the thread that called
/// Monitor::step() or run(), up to the action's timeout; a timeout or
/// Monitor::request_stop() cancels the action (on_cancel callbacks run,
/// on the thread that cancels).  Every member may be called from any
/// thread.
class ActionRun {
public:
    ActionRun();
    ~ActionRun();
    ActionRun(const ActionRun&) = delete;
    ActionRun& operator=(const ActionRun&) = delete;

    /// The world did the action.
    void succeed();
    /// The world did not do the action.  `instead`, if known, is what it
    /// did instead, as an exogenous program of the domain (what a sensor
    /// saw: a door that closed).  The monitor continues from the situation
    /// without the action, the program advanced past it, and decides with
    /// Relevant and Recover as after any disturbance.
    void fail(std::string why, std::optional<Program> instead = std::nullopt);
    /// The action went wrong in a way the monitor should not repair: the
    /// run ends with status Failed.
    void abort(std::string why);

    ActionStatus status() const;
    /// Why it failed or was aborted ("" otherwise).
    std::string message() const;
    /// What happened instead, when it failed and the handler said.
    std::optional<Program> instead() const;

    /// True once the monitor cancelled the action (timeout, or a stop).
    bool cancelled() const;
    /// Runs `callback` when the monitor cancels the action, or at once if
    /// it already has.
    void on_cancel(std::function<void()> callback);

    /// The monitor's side: cancels the action (once; callbacks run here).
    void cancel();
    /// The monitor's side: waits until the action is reported, cancelled,
    /// or `deadline` passes (none: no deadline); returns the status then.
    ActionStatus wait_until(std::optional<std::chrono::steady_clock::time_point> deadline);

private:
    struct State;
    std::unique_ptr<State> state_;
};

/// Starts an action.  It may report through `run` before returning (a
/// blocking action), or keep `run` and report later from another thread.
using ActionHandler = std::function<void(const ActionCall& call, std::shared_ptr<ActionRun> run)>;

/// How the monitor waits for an action.
struct ActionOptions {
    /// Seconds the action may take (0: no limit).  An action not reported
    /// by then is cancelled and counts as failed.
    double timeout_seconds = 0;
};

}  // namespace golem
