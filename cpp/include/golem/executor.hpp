// Performs the robot's actions in the world.
#pragma once

#include <optional>
#include <string>

#include "golem/program.hpp"
#include "golem/situation.hpp"
#include "golem/term.hpp"

namespace golem {

/// What performing an action in the world came to.
struct ExecutionResult {
    bool ok = true;
    std::string message;  ///< why it failed, when it did
    /// When !ok: true if the world did not do the action, a disturbance the
    /// monitor handles (see ActionRun::fail); false (the default) if the
    /// failure ends the run with status Failed.
    bool disturbance = false;
    std::optional<Program> instead = std::nullopt;  ///< for a disturbance: what the world did instead, if known

    static ExecutionResult success() { return {}; }
    /// The world did not do the action (a disturbance).
    static ExecutionResult failure(std::string why, std::optional<Program> instead = std::nullopt) {
        return {false, std::move(why), true, std::move(instead)};
    }
    /// An error that ends the run.
    static ExecutionResult error(std::string why) { return {false, std::move(why), false, std::nullopt}; }
};

/// Called with every primitive action the robot commits to, before the
/// monitor asks for exogenous events.  The default does nothing: the
/// paper's simulation mode.
class ActionExecutor {
public:
    virtual ~ActionExecutor() = default;
    /// Performs `action`, which the robot's model takes from `before` to
    /// `after`, on the thread that steps the monitor.  A failure that is a
    /// disturbance is handled by the monitor; any other ends the run with
    /// status Failed.  For actions that take time, or a handler per
    /// action, see Monitor::on_action.
    virtual ExecutionResult execute(const Term& action, const Situation& before, const Situation& after) = 0;
};

/// Simulation mode: every action succeeds and nothing moves.
class SimulatedExecutor : public ActionExecutor {
public:
    ExecutionResult execute(const Term&, const Situation&, const Situation&) override { return {}; }
};

}  // namespace golem
