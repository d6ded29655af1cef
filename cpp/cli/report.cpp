// golem report: a recorded run as one self-contained HTML page
// (docs/design.md, "The run report").
#include "report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "golem/error.hpp"
#include "options.hpp"
#include "report_page.hpp"
#include "trace_file.hpp"

namespace golem_cli {

using nlohmann::json;

namespace {

bool strings(const json& value) {
    return value.is_array() && std::all_of(value.begin(), value.end(), [](const json& v) { return v.is_string(); });
}

/// The field's list of atoms, or an error naming the event.
std::vector<std::string> atoms(const json& event, const char* name, const std::string& where) {
    const auto field = event.find(name);
    if (field == event.end()) return {};
    if (!strings(*field)) throw golem::Error(where + ": the event's " + name + " is not a list of atoms");
    return field->get<std::vector<std::string>>();
}

/// Checks that the world at the end is the start's with every recorded
/// change: a report draws the changes, and must not draw a trace whose
/// changes were cut or edited.
void check_world_changes(const RecordedTrace& trace) {
    std::set<std::string> world;
    for (const auto& atom : trace.start["world"]) world.insert(atom.get<std::string>());
    for (std::size_t i = 0; i < trace.events.size(); ++i) {
        const json& event = trace.events[i];
        for (const auto& atom : atoms(event, "removed", trace.where[i])) world.erase(atom);
        for (const auto& atom : atoms(event, "added", trace.where[i])) world.insert(atom);
        if (event["event"] == "end" && event.contains("world")) {
            const auto at_end = atoms(event, "world", trace.where[i]);
            if (std::set<std::string>(at_end.begin(), at_end.end()) != world)
                throw golem::Error(trace.where[i] +
                                   ": the world at the end is not the start's with the recorded changes (an edited trace?)");
        }
    }
}

/// JSON that may stand inside a <script> element: no "<" at all, so no
/// "</script>" or "<!--" in an atom can end or change the element.
std::string script_safe(const json& value) {
    const std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        if (c == '<')
            out += "\\u003c";
        else
            out += c;
    }
    return out;
}

}  // namespace

int report(const ReportOptions& options) {
    const RecordedTrace trace = read_trace(options.trace_file);
    if (!trace.start.contains("world") || !strings(trace.start["world"]))
        throw golem::Error(trace.start_where +
                           ": the trace has no world states to draw: record it with golem run --trace jsonl --world");
    if (trace.start.contains("drawings") && !strings(trace.start["drawings"]))
        throw golem::Error(trace.start_where + ": the start event's drawings are not a list of terms");
    check_world_changes(trace);

    const json run{{"start", trace.start}, {"events", trace.events}};
    std::string page = kReportPage;
    const std::string marker = "/*GOLEM_RUN*/";
    page.replace(page.find(marker), marker.size(), script_safe(run));

    std::filesystem::path output = options.output;
    if (output.empty()) output = std::filesystem::path(options.trace_file).replace_extension(".html");
    std::ofstream out(output, std::ios::binary);
    out << page;
    out.close();
    if (!out) throw golem::Error(output.string() + ": cannot write the report");

    std::size_t steps = 0, disturbances = 0, recoveries = 0;
    for (const auto& event : trace.events) {
        steps += event["event"] == "step";
        disturbances += event["event"] == "exogenous" && !event.value("actions", json::array()).empty();
        recoveries += event["event"] == "recovery";
    }
    std::cout << "wrote " << output.string() << ": " << steps << " steps, " << disturbances << " disturbances, "
              << recoveries << " recoveries\n";
    return kCompleted;
}

}  // namespace golem_cli
