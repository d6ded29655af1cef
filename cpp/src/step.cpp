#include "golem/step.hpp"

#include "golem/action.hpp"
#include "golem/verifier.hpp"

namespace golem {

namespace {

/// One enum's names, in both directions.
template <typename Enum>
struct Name {
    Enum value;
    const char* name;
};

constexpr Name<Status> kStatus[] = {{Status::Running, "running"},     {Status::Completed, "completed"},
                                    {Status::Stuck, "stuck"},         {Status::Unrecoverable, "unrecoverable"},
                                    {Status::Stopped, "stopped"},     {Status::Failed, "failed"},
                                    {Status::BudgetExhausted, "budget_exhausted"}};
constexpr Name<Mode> kMode[] = {{Mode::Cautious, "cautious"}, {Mode::Brave, "brave"}};
constexpr Name<Evaluator> kEvaluator[] = {{Evaluator::Native, "native"}, {Evaluator::Regression, "regression"}};
constexpr Name<ExogenousOutcome> kOutcome[] = {{ExogenousOutcome::None, "none"},
                                               {ExogenousOutcome::Irrelevant, "irrelevant"},
                                               {ExogenousOutcome::Recovered, "recovered"},
                                               {ExogenousOutcome::Unrecoverable, "unrecoverable"},
                                               {ExogenousOutcome::Impossible, "impossible"}};
constexpr Name<Recovery> kRecovery[] = {
    {Recovery::Fast, "fast"}, {Recovery::Reference, "reference"}, {Recovery::UndoFirst, "undo-first"}};
constexpr Name<Lookahead> kLookahead[] = {{Lookahead::Complete, "complete"}, {Lookahead::Reference, "reference"}};
constexpr Name<ActionStatus> kActionStatus[] = {{ActionStatus::Running, "running"},
                                                {ActionStatus::Succeeded, "succeeded"},
                                                {ActionStatus::Failed, "failed"},
                                                {ActionStatus::Aborted, "aborted"}};
constexpr Name<Property> kProperty[] = {{Property::Weak, "weak"},
                                       {Property::Strong, "strong"},
                                       {Property::EvenStronger, "even-stronger"},
                                       {Property::System, "system"}};
constexpr Name<Verdict> kVerdict[] = {{Verdict::Holds, "holds"}, {Verdict::Fails, "fails"}, {Verdict::Unknown, "unknown"}};

template <typename Enum, std::size_t N>
const char* name_of(const Name<Enum> (&table)[N], Enum value) noexcept {
    for (const auto& entry : table)
        if (entry.value == value) return entry.name;
    return table[0].name;
}

template <typename Enum, std::size_t N>
std::optional<Enum> value_of(const Name<Enum> (&table)[N], std::string_view name) {
    for (const auto& entry : table)
        if (name == entry.name) return entry.value;
    return std::nullopt;
}

template <typename Enum, std::size_t N>
std::vector<std::string> names(const Name<Enum> (&table)[N]) {
    std::vector<std::string> out;
    for (const auto& entry : table) out.emplace_back(entry.name);
    return out;
}

}  // namespace

// Each enum's three functions, from its one table: to_string,
// from_string and names_of (the enum and its table are named once).
#define GOLEM_ENUM_NAMES(Enum, table)                                                                 \
    const char* to_string(Enum value) noexcept { return name_of(table, value); }                     \
    template <>                                                                                       \
    std::optional<Enum> from_string<Enum>(std::string_view name) { return value_of(table, name); }   \
    template <>                                                                                       \
    std::vector<std::string> names_of<Enum>() { return names(table); }

GOLEM_ENUM_NAMES(Status, kStatus)
GOLEM_ENUM_NAMES(Mode, kMode)
GOLEM_ENUM_NAMES(Evaluator, kEvaluator)
GOLEM_ENUM_NAMES(ExogenousOutcome, kOutcome)
GOLEM_ENUM_NAMES(Recovery, kRecovery)
GOLEM_ENUM_NAMES(Lookahead, kLookahead)
GOLEM_ENUM_NAMES(ActionStatus, kActionStatus)
GOLEM_ENUM_NAMES(Property, kProperty)
GOLEM_ENUM_NAMES(Verdict, kVerdict)

#undef GOLEM_ENUM_NAMES

}  // namespace golem
