// Reading a recorded JSONL trace (docs/design.md, "The run contract").
#include "trace_file.hpp"

#include <fstream>

#include "golem/error.hpp"
#include "input_files.hpp"

namespace golem_cli {

using nlohmann::json;

RecordedTrace read_trace(const std::string& path) {
    if (const auto problem = golem::detail::input_file_problem(path))
        throw golem::Error(path + ": the trace " + *problem);
    std::ifstream in(path);
    if (!in) throw golem::Error(path + ": cannot read the trace");
    RecordedTrace trace;
    std::string line;
    std::size_t number = 0;
    for (;;) {
        const golem::detail::LineRead read = golem::detail::read_bounded_line(in, line);
        if (read == golem::detail::LineRead::End) break;
        ++number;
        const std::string where = path + ":" + std::to_string(number);
        if (read == golem::detail::LineRead::TooLong)
            throw golem::Error(where + ": the line is longer than " +
                               std::to_string(golem::detail::kMaxLineBytes >> 20) + " MiB");
        if (line.empty()) continue;
        if (golem::detail::json_too_deep(line))
            throw golem::Error(where + ": the event nests deeper than " +
                               std::to_string(golem::detail::kMaxJsonNesting) + " levels");
        json event;
        try {
            event = json::parse(line);
        } catch (const json::exception& e) {
            if (in.peek() == EOF) break;  // a run killed mid-write leaves a partial last line
            throw golem::Error(where + ": not a JSON event: " + e.what());
        }
        if (!event.is_object()) throw golem::Error(where + ": not a JSON event (an object)");
        const auto kind = event.find("event");
        if (kind == event.end() || !kind->is_string())
            throw golem::Error(where + ": the event has no \"event\" field naming its kind");
        if (*kind == "start") {
            trace.start = std::move(event);
            trace.start_where = where;
            continue;
        }
        if (trace.start.is_null()) throw golem::Error(where + ": events before the start event");
        trace.events.push_back(std::move(event));
        trace.where.push_back(where);
    }
    if (trace.start.is_null()) throw golem::Error(path + ": no start event");
    return trace;
}

}  // namespace golem_cli
