// Each option enum has one table of names: to_string and from_string are
// its two directions, and the JSONL trace and golem replay use it.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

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
    // names_of lists each value's name, in the order of the values
    std::vector<std::string> printed;
    for (const Enum value : values) printed.emplace_back(golem::to_string(value));
    CHECK(golem::names_of<Enum>() == printed);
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
    round_trips({golem::Property::Weak, golem::Property::Strong, golem::Property::EvenStronger, golem::Property::System});
}

TEST_CASE("the command line offers each option enum's names as its choices", "[names][cli]") {
    const auto help = golem_test::cli("run --help", false).out;
    CHECK_THAT(help, Catch::Contains("{cautious,brave}"));
    CHECK_THAT(help, Catch::Contains("{fast,reference,undo-first}"));
    CHECK_THAT(help, Catch::Contains("{complete,reference}"));
    CHECK_THAT(help, Catch::Contains("{native,regression}"));
    CHECK_THAT(golem_test::cli("verify --help", false).out, Catch::Contains("{weak,strong,even-stronger,system}"));
}

TEST_CASE("a failed run's status prints as failed", "[names]") {
    CHECK(std::string(golem::to_string(golem::Status::Failed)) == "failed");
    CHECK(std::string(golem::to_string(golem::Recovery::UndoFirst)) == "undo-first");
}
