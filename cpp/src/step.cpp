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

const char* to_string(Status status) noexcept { return name_of(kStatus, status); }
const char* to_string(Mode mode) noexcept { return name_of(kMode, mode); }
const char* to_string(Evaluator evaluator) noexcept { return name_of(kEvaluator, evaluator); }
const char* to_string(ExogenousOutcome outcome) noexcept { return name_of(kOutcome, outcome); }
const char* to_string(Recovery recovery) noexcept { return name_of(kRecovery, recovery); }
const char* to_string(Lookahead lookahead) noexcept { return name_of(kLookahead, lookahead); }
const char* to_string(ActionStatus status) noexcept { return name_of(kActionStatus, status); }
const char* to_string(Property property) noexcept { return name_of(kProperty, property); }
const char* to_string(Verdict verdict) noexcept { return name_of(kVerdict, verdict); }

template <>
std::optional<Status> from_string<Status>(std::string_view name) { return value_of(kStatus, name); }
template <>
std::optional<Mode> from_string<Mode>(std::string_view name) { return value_of(kMode, name); }
template <>
std::optional<Evaluator> from_string<Evaluator>(std::string_view name) { return value_of(kEvaluator, name); }
template <>
std::optional<ExogenousOutcome> from_string<ExogenousOutcome>(std::string_view name) {
    return value_of(kOutcome, name);
}
template <>
std::optional<Recovery> from_string<Recovery>(std::string_view name) { return value_of(kRecovery, name); }
template <>
std::optional<Lookahead> from_string<Lookahead>(std::string_view name) { return value_of(kLookahead, name); }
template <>
std::optional<ActionStatus> from_string<ActionStatus>(std::string_view name) { return value_of(kActionStatus, name); }
template <>
std::optional<Property> from_string<Property>(std::string_view name) { return value_of(kProperty, name); }
template <>
std::optional<Verdict> from_string<Verdict>(std::string_view name) { return value_of(kVerdict, name); }

template <>
std::vector<std::string> names_of<Status>() { return names(kStatus); }
template <>
std::vector<std::string> names_of<Mode>() { return names(kMode); }
template <>
std::vector<std::string> names_of<Evaluator>() { return names(kEvaluator); }
template <>
std::vector<std::string> names_of<ExogenousOutcome>() { return names(kOutcome); }
template <>
std::vector<std::string> names_of<Recovery>() { return names(kRecovery); }
template <>
std::vector<std::string> names_of<Lookahead>() { return names(kLookahead); }
template <>
std::vector<std::string> names_of<ActionStatus>() { return names(kActionStatus); }
template <>
std::vector<std::string> names_of<Property>() { return names(kProperty); }
template <>
std::vector<std::string> names_of<Verdict>() { return names(kVerdict); }

}  // namespace golem
