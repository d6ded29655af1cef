// Internal: MonitorOptions as the JSONL trace's start event records them
// (docs/design.md, "JSONL events"), both ways, for the trace and for
// golem replay.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "golem/monitor.hpp"

namespace golem::detail {

/// The options' fields of a start event, in the order the event writes
/// them.
nlohmann::ordered_json options_json(const MonitorOptions& options);

/// The options a start event records, `defaults` for the fields it does
/// not have.  Throws golem::Error naming `where` and the field when a
/// field is of the wrong type or names no such value.
MonitorOptions options_from_json(const nlohmann::json& start, MonitorOptions defaults, const std::string& where);

}  // namespace golem::detail
