// What one monitored step did, and how a monitored run ended: the
// explicit result types of golem::Monitor.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "golem/program.hpp"
#include "golem/situation.hpp"
#include "golem/term.hpp"

namespace golem {

/// Brave or cautious on-line interpretation (Section 3 of the paper).
enum class Mode { Brave, Cautious };

/// How fluents are evaluated.  Both give the same answers in the same
/// order; native is fast (each query a lookup), regression is the
/// paper's (each query regresses down the whole history).
enum class Evaluator { Native, Regression };

/// How recovery finds its plan.  Fast and Reference find the same plan
/// (the paper's: the first shortest in declaration order).
enum class Recovery {
    Fast,       ///< breadth-first over distinct world states
    Reference,  ///< the paper's iterative deepening over action sequences
    UndoFirst   ///< the domain's undo/3 plan when it works (not necessarily shortest), else Fast
};

/// How "can the rest still terminate off-line?" is answered.
enum class Lookahead {
    Complete,   ///< the paper's depth-first search, then a complete search where it does not answer
    Reference   ///< the paper's depth-first search only (may never return)
};

/// What kind of program step Trans took.
enum class StepKind { Action, Test };

/// Where a monitored run stands.
enum class Status {
    Running,        ///< more steps to take
    Completed,      ///< the program is final: it terminated
    Stuck,          ///< no step the interpreter may commit to
    Unrecoverable,  ///< a relevant disturbance no plan within the bound repairs
    Stopped,        ///< request_stop() ended the run
    Failed,         ///< an executor reported failure or an error was raised
    BudgetExhausted ///< a search (recovery, termination check, exogenous program) stopped at its budget
                    ///< before it had an answer; the message names the budget
};

/// What the monitor made of the exogenous program after a step.
enum class ExogenousOutcome {
    None,           ///< nothing happened (noOp)
    Irrelevant,     ///< the rest of the program still terminates
    Recovered,      ///< relevant; a recovery plan was prefixed
    Unrecoverable,  ///< relevant; no plan within the bound
    Impossible      ///< the exogenous program cannot happen here; ignored
};

/// One Trans step the robot committed to.
struct Step {
    std::size_t number = 0;           ///< 1 for the first step of a run
    StepKind kind = StepKind::Test;
    std::optional<Term> action;       ///< the primitive action, for Action steps
    Program program;                  ///< the program that remains after the step
    Situation situation;              ///< the situation after the step
};

/// A step whose action the world did not do (ActionRun::fail, or a
/// timeout): the monitor went on from the situation before it.
struct ActionFailure {
    Term action;
    std::string message;  ///< why, as the handler said (or the timeout)
};

/// The exogenous program seen after a step and what the monitor did.
struct ExogenousReport {
    Program program;                  ///< as reported (noOp when nothing)
    ExogenousOutcome outcome = ExogenousOutcome::None;
    std::vector<Term> actions;        ///< the actions it performed, in order
    std::vector<Term> plan;           ///< the recovery plan, when Recovered
    Program next_program;             ///< what execution resumes with
    Situation next_situation;         ///< where execution resumes
    bool shortest = true;             ///< false for an undo plan (Recovery::UndoFirst)
    std::string reason;               ///< when Unrecoverable, which bound stopped the search;
                                      ///< when Impossible, which action and precondition failed
    /// True when the disturbance mattered (Relevant of Section 4.2).
    bool relevant() const noexcept {
        return outcome == ExogenousOutcome::Recovered || outcome == ExogenousOutcome::Unrecoverable;
    }
};

/// Everything one call of Monitor::step() did.
struct StepResult {
    Status status = Status::Running;          ///< Running, or how the run ended
    std::optional<Step> step;                 ///< empty when no step was taken
    std::optional<ExogenousReport> exogenous; ///< empty when no step was taken
    std::string message;                      ///< why the run ended, if it did
    std::optional<ActionFailure> failure = std::nullopt;  ///< the step's action failed (a disturbance)
};

/// How a whole monitored run ended.
struct Outcome {
    Status status = Status::Running;
    std::size_t steps = 0;            ///< Trans steps taken
    Program program;                  ///< the program left
    Situation situation;              ///< the final situation
    std::string message;              ///< a sentence for the user
};

/// "completed", "stuck", ... as in the JSONL trace.
/// The value `name` denotes, for each enum above (the names to_string
/// prints: "cautious", "undo-first", "failed"), or nothing when it names
/// none.  One table per enum gives both directions.
template <typename Enum>
std::optional<Enum> from_string(std::string_view name);

/// Every name of an enum above, in the order of its values (the choices
/// of the CLI option that takes it).  From the same table as to_string.
template <typename Enum>
std::vector<std::string> names_of();

const char* to_string(Status status) noexcept;
const char* to_string(Mode mode) noexcept;
const char* to_string(Evaluator evaluator) noexcept;
const char* to_string(ExogenousOutcome outcome) noexcept;
const char* to_string(Recovery recovery) noexcept;
const char* to_string(Lookahead lookahead) noexcept;

}  // namespace golem
