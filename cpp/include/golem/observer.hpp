// The events of a monitored run, for traces and applications.
#pragma once

#include <cstddef>

#include "golem/step.hpp"

namespace golem {

class Monitor;

/// How far a long search has got: a recovery's breadth-first search for
/// a plan, the complete lookahead's breadth-first share, or golem
/// verify's search of the closed loop.  Told about once a second after
/// the search has run for a second.
struct SearchProgress {
    enum class Search { Recovery, Lookahead, Verify };
    Search search = Search::Recovery;
    std::size_t tested = 0;  ///< worlds (recovery), configurations (lookahead), or configurations and monitor
                             ///< calls (verify) tested so far
    std::size_t depth = 0;   ///< the plan length being tried (recovery), the steps of the run (verify); 0 for
                             ///< the lookahead
    double seconds = 0;      ///< since the search began
};

/// Hears about a monitored run as it happens.  Every method has an empty
/// default, so an observer overrides only what it needs.  Observers are
/// called on the thread that calls Monitor::step() or run(), one at a
/// time, in the order they were added.
class Observer {
public:
    virtual ~Observer() = default;
    /// Before the first step.
    virtual void on_start(const Monitor&) {}
    /// After each Trans step the robot committed to (and the executor
    /// performed it).
    virtual void on_step(const Step&) {}
    /// After a step whose action the world did not do (before the monitor
    /// looks at it, as at a disturbance).
    virtual void on_action_failed(const Step&, const ActionFailure&) {}
    /// After the monitor looked at what happened after a step.
    virtual void on_exogenous(const Step&, const ExogenousReport&) {}
    /// After a recovery plan was prefixed (outcome Recovered).
    virtual void on_recovery(const Step&, const ExogenousReport&) {}
    /// Once, when the run has ended.
    virtual void on_end(const Outcome&) {}
    /// During a search that has run longer than a second, about once a
    /// second, from inside the search: say something, do not ask the
    /// monitor or the situation anything.
    virtual void on_search_progress(const SearchProgress&) {}
};

}  // namespace golem
