// Reading a recorded JSONL trace (docs/design.md, "The run contract"), for
// golem replay and golem report.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace golem_cli {

/// A trace as recorded: its start event and every event after it.
struct RecordedTrace {
    nlohmann::json start;
    std::string start_where;           ///< "FILE:LINE" of the start event
    std::vector<nlohmann::json> events;  ///< every event but the start, in order
    std::vector<std::string> where;      ///< "FILE:LINE" of each event
};

/// Reads the trace at path; a partial last line (a run killed mid-write)
/// is left out. Throws golem::Error naming the file and line of what is
/// not a trace.
RecordedTrace read_trace(const std::string& path);

}  // namespace golem_cli
