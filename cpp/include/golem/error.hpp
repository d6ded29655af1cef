// The exceptions golem throws: one base class, one subclass per kind of
// thing a user got wrong (or the engine did), each with a message that
// says what to fix.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace golem {

/// Base of every exception golem throws.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A domain file that cannot be loaded: missing, unreadable, a syntax
/// error, a clause that raises, or a domain that lacks what golem needs.
class LoadError : public Error {
public:
    LoadError(std::string file, std::size_t line, const std::string& problem);
    /// The file the problem is in.
    const std::string& file() const noexcept { return file_; }
    /// Its line, or 0 when the problem has no single line.
    std::size_t line() const noexcept { return line_; }
    /// The problem, without the location.
    const std::string& problem() const noexcept { return problem_; }

private:
    std::string file_;
    std::size_t line_;
    std::string problem_;
};

/// A program that cannot be read or does not fit its domain (syntax
/// error, unknown action or procedure, wrong arity, forbidden condition).
class ProgramError : public Error {
public:
    using Error::Error;
};

/// Exogenous input that cannot be used: unreadable, unknown action, or a
/// program that cannot happen in the current situation.  Carries the
/// input's location when it came from a file.
class ExogenousError : public Error {
public:
    explicit ExogenousError(const std::string& message) : Error(message) {}
    ExogenousError(std::string file, std::size_t line, const std::string& problem);
    const std::string& file() const noexcept { return file_; }
    std::size_t line() const noexcept { return line_; }

private:
    std::string file_;
    std::size_t line_ = 0;
};

/// An unexpected error raised inside Prolog (for example by a domain's
/// axiom while a program runs), with Prolog's own message.
class PrologError : public Error {
public:
    using Error::Error;
};

/// A search that ran out of its budget (the message names the budget).
class BudgetError : public Error {
public:
    using Error::Error;
};

/// A step interrupted by Monitor::request_stop().
class Interrupted : public Error {
public:
    using Error::Error;
};

/// Misuse of the API, such as stepping a monitor that has ended.
class UsageError : public Error {
public:
    using Error::Error;
};

}  // namespace golem
