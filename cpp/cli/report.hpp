// golem report: a recorded run as one self-contained HTML page
// (docs/design.md, "The run report").
#pragma once

#include <string>

namespace golem_cli {

struct ReportOptions {
    std::string trace_file;  ///< a trace written by golem run --trace jsonl --world
    std::string output;      ///< the page to write; empty: TRACE with .html for its extension
};

/// Writes the report page; throws golem::Error naming the file and line
/// of what it cannot report.
int report(const ReportOptions& options);

}  // namespace golem_cli
