// Performs the robot's actions in the world.
#pragma once

#include <string>

#include "golem/situation.hpp"
#include "golem/term.hpp"

namespace golem {

/// What performing an action in the world came to.
struct ExecutionResult {
    bool ok = true;
    std::string message;  ///< why it failed, when it did
};

/// Called with every primitive action the robot commits to, before the
/// monitor asks for exogenous events.  The default does nothing: the
/// paper's simulation mode.
class ActionExecutor {
public:
    virtual ~ActionExecutor() = default;
    /// Performs `action`, which the robot's model takes from `before` to
    /// `after`.  A failure ends the run with status Failed.
    virtual ExecutionResult execute(const Term& action, const Situation& before, const Situation& after) = 0;
};

/// Simulation mode: every action succeeds and nothing moves.
class SimulatedExecutor : public ActionExecutor {
public:
    ExecutionResult execute(const Term&, const Situation&, const Situation&) override { return {}; }
};

}  // namespace golem
