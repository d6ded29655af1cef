// Bounded reading of the files and lines golem is given (exogenous
// files, traces, the interactive prompt): regular files only, of a
// bounded size, with bounded lines, so that /dev/zero or a line without
// end is an error rather than unbounded memory.  See docs/robustness.md.
#pragma once

#include <cstddef>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <string_view>

namespace golem::detail {

inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;  // 64 MiB
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;        // 1 MiB
inline constexpr std::size_t kMaxJsonNesting = 64;  // a JSONL event nests 3 deep

/// Why `file` cannot be read as an input file (missing, a directory, a
/// device or FIFO, larger than kMaxInputFileBytes, unreadable), or
/// nothing when it can.
std::optional<std::string> input_file_problem(const std::filesystem::path& file);

enum class LineRead { Line, End, TooLong };

/// Reads one line (without its newline) of at most kMaxLineBytes.
LineRead read_bounded_line(std::istream& in, std::string& line);

/// Whether a JSON text nests its arrays and objects deeper than
/// kMaxJsonNesting (the JSON parser and printer recurse).
bool json_too_deep(std::string_view text);

}  // namespace golem::detail
