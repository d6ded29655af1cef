// golem verify: the correctness properties of Section 6 of the paper,
// checked exhaustively within stated bounds (prolog/golem/verify.pl).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "golem/monitor.hpp"
#include "golem/observer.hpp"
#include "golem/program.hpp"
#include "golem/step.hpp"

namespace golem {

/// Which of Section 6's properties is checked.
enum class Property {
    Weak,          ///< whenever Monitor gives a program, it has an off-line execution
                   ///< ending where P holds
    Strong,        ///< Monitor always gives such a program
    EvenStronger,  ///< and every terminating off-line execution of it ends where P
                   ///< holds
    System         ///< every monitored execution that terminates ends where P holds
};

/// What a verification found.
enum class Verdict {
    Holds,   ///< within the bounds, the property holds
    Fails,   ///< a counterexample was found
    Unknown  ///< a budget stopped the search first
};

/// "weak", "strong", "even-stronger", "system"; "holds", "fails", "unknown".
const char* to_string(Property property) noexcept;
const char* to_string(Verdict verdict) noexcept;

/// The bounds and the monitor of a verification.
struct VerifyOptions {
    Property property = Property::Strong;
    std::optional<std::string> post;           ///< P, a condition; none: the test the program ends in
    std::optional<std::string> pre;            ///< Q, a condition on the situation s; none: true
    std::size_t disturbances = 1;              ///< most disturbances (non-empty exogenous programs) on a run
    std::size_t exo_length = 1;                ///< most actions in one exogenous program
    std::optional<std::string> exo_actions;    ///< the exogenous actions tried, as terms separated by
                                               ///< commas (instances of them); none: all declared
    std::size_t max_steps = 0;                 ///< most steps of a run (0: no limit)
    std::size_t max_configurations = 1000000;  ///< budget (0: no limit)
    double seconds = 0;                        ///< budget (0: no limit)
    std::size_t threads = 1;  ///< Prolog threads examining configurations side by side (the answer and the
                              ///< counts do not depend on it)
    MonitorOptions monitor;                    ///< mode, recovery and budgets of the monitor checked
                                               ///< (its max_steps is not used: see max_steps)
    /// Told about once a second, after the first, how far the search has got
    /// (Search::Verify), and about any long search of the monitor inside it
    /// (from inside the search: say something, ask nothing of golem).
    std::function<void(const SearchProgress&)> on_progress;
};

/// What the search met, whatever its answer.
struct VerifyCounts {
    std::size_t configurations = 0;  ///< distinct configurations (program, world) examined
    std::size_t disturbances = 0;    ///< non-empty exogenous programs tried at monitor calls
    std::size_t worlds = 0;          ///< distinct worlds among the configurations
    std::size_t final = 0;           ///< runs that terminated
    std::size_t stuck = 0;           ///< runs that got stuck
    std::size_t unrecoverable = 0;   ///< runs that ended unrecoverable
    std::size_t cut = 0;             ///< runs cut at max_steps
    std::size_t depth = 0;           ///< most steps of a configuration examined
};

/// The answer of verify().
struct Verification {
    Verdict verdict = Verdict::Holds;
    std::string message;  ///< one line: the answer, and for Fails what happened
    VerifyCounts counts;
    /// Fails: the exogenous programs of the monitor calls up to the failing
    /// one, one per step ("noOp" where nothing happened), as an exogenous
    /// file lists them (golem run --exo replays the run).
    std::vector<std::string> exogenous;
    std::size_t step = 0;  ///< Fails: the step after which it fails
    std::string budget;    ///< Unknown: configurations, seconds or check (a check of
                           ///< the monitor)
};

/// Explores every run of the closed loop (the program, the monitor, and
/// every disturbance allowed at every monitor call) within the bounds,
/// and checks the property at each monitor call (or, for System, at each
/// end).  The first counterexample found has the fewest disturbances and
/// then the fewest steps.  Throws ProgramError for a bad condition or
/// action pattern, UsageError when the domain cannot use the native
/// evaluator.
Verification verify(const Program& program, const VerifyOptions& options);

}  // namespace golem
