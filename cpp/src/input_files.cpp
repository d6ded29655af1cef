#include "input_files.hpp"

#include <fstream>
#include <system_error>

namespace golem::detail {

namespace fs = std::filesystem;

std::optional<std::string> input_file_problem(const fs::path& file) {
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (ec || !fs::exists(status)) return std::string("no such file");
    if (fs::is_directory(status)) return std::string("is a directory, not a file");
    if (!fs::is_regular_file(status))
        return std::string("is not a regular file (a device, FIFO or socket); give a regular file");
    const auto size = fs::file_size(file, ec);
    if (!ec && size > kMaxInputFileBytes)
        return "is larger than " + std::to_string(kMaxInputFileBytes >> 20) + " MiB";
    if (!std::ifstream(file)) return std::string("cannot be read (permission denied)");
    return std::nullopt;
}

LineRead read_bounded_line(std::istream& in, std::string& line) {
    line.clear();
    std::streambuf* buffer = in.rdbuf();
    for (;;) {
        const auto c = buffer->sbumpc();
        if (c == std::char_traits<char>::eof()) {
            in.setstate(std::ios::eofbit);
            return line.empty() ? LineRead::End : LineRead::Line;
        }
        if (c == '\n') return LineRead::Line;
        if (line.size() == kMaxLineBytes) return LineRead::TooLong;
        line.push_back(static_cast<char>(c));
    }
}

bool json_too_deep(std::string_view text) {
    std::size_t depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonNesting) return true;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return false;
}

}  // namespace golem::detail
