// Each option enum has one table of names: to_string and from_string are
// its two directions, and the JSONL trace and golem replay use it.
#include <catch2/catch.hpp>

#include <string>

#include "golem/golem.hpp"

namespace {

template <typename Enum>
void round_trips(std::initializer_list<Enum> values) {
    for (const Enum value : values) {
        const std::string name = golem::to_string(value);
        INFO(name);
        const auto back = golem::from_string<Enum>(name);
        REQUIRE(back);
        CHECK(*back == value);
    }
    CHECK_FALSE(golem::from_string<Enum>("no such name"));
}

}  // namespace

TEST_CASE("every option enum's names read back as the value they print", "[names]") {
    round_trips({golem::Mode::Cautious, golem::Mode::Brave});
    round_trips({golem::Evaluator::Native, golem::Evaluator::Regression});
    round_trips({golem::Recovery::Fast, golem::Recovery::Reference, golem::Recovery::UndoFirst});
    round_trips({golem::Lookahead::Complete, golem::Lookahead::Reference});
    round_trips({golem::Status::Running, golem::Status::Completed, golem::Status::Stuck, golem::Status::Unrecoverable,
                 golem::Status::Stopped, golem::Status::Failed, golem::Status::BudgetExhausted});
    round_trips({golem::ExogenousOutcome::None, golem::ExogenousOutcome::Irrelevant, golem::ExogenousOutcome::Recovered,
                 golem::ExogenousOutcome::Unrecoverable, golem::ExogenousOutcome::Impossible});
}

TEST_CASE("a failed run's status prints as failed", "[names]") {
    CHECK(std::string(golem::to_string(golem::Status::Failed)) == "failed");
    CHECK(std::string(golem::to_string(golem::Recovery::UndoFirst)) == "undo-first");
}
