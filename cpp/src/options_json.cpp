#include "options_json.hpp"

#include "golem/error.hpp"

namespace golem::detail {

using json = nlohmann::json;

nlohmann::ordered_json options_json(const MonitorOptions& options) {
    return {{"mode", to_string(options.mode)},
            {"evaluator", to_string(options.evaluator)},
            {"max_recovery", options.max_recovery},
            {"recovery", to_string(options.recovery)},
            {"lookahead", to_string(options.lookahead)},
            {"recovery_nodes", options.recovery_nodes},
            {"recovery_seconds", options.recovery_seconds},
            {"lookahead_inferences", options.lookahead_inferences},
            {"max_steps", options.max_steps}};
}

namespace {

[[noreturn]] void bad_field(const std::string& where, const char* name, const json& value, const char* what) {
    throw Error(where + ": the start event's " + name + " is " + value.dump() + ", not " + what);
}

template <typename Enum>
void read_name(const json& start, const char* name, Enum& out, const std::string& where) {
    const auto it = start.find(name);
    if (it == start.end()) return;
    const auto value = it->is_string() ? from_string<Enum>(it->get<std::string>()) : std::nullopt;
    if (!value) bad_field(where, name, *it, "one of the names golem writes there");
    out = *value;
}

template <typename Number>
void read_number(const json& start, const char* name, Number& out, const std::string& where) {
    const auto it = start.find(name);
    if (it == start.end()) return;
    if (!it->is_number() || (std::is_integral<Number>::value && !it->is_number_unsigned()))
        bad_field(where, name, *it, std::is_integral<Number>::value ? "a whole number of 0 or more" : "a number");
    out = it->get<Number>();
}

}  // namespace

MonitorOptions options_from_json(const json& start, MonitorOptions defaults, const std::string& where) {
    MonitorOptions o = defaults;
    read_name(start, "mode", o.mode, where);
    read_name(start, "evaluator", o.evaluator, where);
    read_name(start, "recovery", o.recovery, where);
    read_name(start, "lookahead", o.lookahead, where);
    read_number(start, "max_recovery", o.max_recovery, where);
    read_number(start, "recovery_nodes", o.recovery_nodes, where);
    read_number(start, "recovery_seconds", o.recovery_seconds, where);
    read_number(start, "lookahead_inferences", o.lookahead_inferences, where);
    read_number(start, "max_steps", o.max_steps, where);
    return o;
}

}  // namespace golem::detail
