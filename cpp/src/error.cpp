#include "golem/error.hpp"

namespace golem {

namespace {
std::string located(const std::string& file, std::size_t line, const std::string& problem) {
    return file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + problem;
}
}  // namespace

ExogenousError::ExogenousError(std::string file, std::size_t line, const std::string& problem)
    : Error(located(file, line, problem)),
      file_(std::move(file)),
      line_(line) {}

LoadError::LoadError(std::string file, std::size_t line, const std::string& problem)
    : Error(located(file, line, problem)),
      file_(std::move(file)),
      line_(line),
      problem_(problem) {}

}  // namespace golem
