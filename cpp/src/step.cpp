#include "golem/step.hpp"

namespace golem {

const char* to_string(Status status) noexcept {
    switch (status) {
        case Status::Running: return "running";
        case Status::Completed: return "completed";
        case Status::Stuck: return "stuck";
        case Status::Unrecoverable: return "unrecoverable";
        case Status::Stopped: return "stopped";
        case Status::Failed: return "error";
    }
    return "error";
}

const char* to_string(Mode mode) noexcept { return mode == Mode::Brave ? "brave" : "cautious"; }

const char* to_string(Evaluator evaluator) noexcept {
    return evaluator == Evaluator::Native ? "native" : "regression";
}

const char* to_string(ExogenousOutcome outcome) noexcept {
    switch (outcome) {
        case ExogenousOutcome::None: return "none";
        case ExogenousOutcome::Irrelevant: return "irrelevant";
        case ExogenousOutcome::Recovered: return "recovered";
        case ExogenousOutcome::Unrecoverable: return "unrecoverable";
        case ExogenousOutcome::Impossible: return "impossible";
    }
    return "none";
}

const char* to_string(Recovery recovery) noexcept {
    switch (recovery) {
        case Recovery::Fast: return "fast";
        case Recovery::Reference: return "reference";
        case Recovery::UndoFirst: return "undo-first";
    }
    return "fast";
}

const char* to_string(Lookahead lookahead) noexcept {
    return lookahead == Lookahead::Complete ? "complete" : "reference";
}

}  // namespace golem
