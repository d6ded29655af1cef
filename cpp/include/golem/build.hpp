// Golog programs and conditions built in C++ instead of written as text.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

namespace golem {

class Domain;
class Program;

namespace build {

/// An argument of an action, procedure call or condition atom: an atom
/// (quoted as Prolog needs) or an integer.
class Arg {
public:
    Arg(const char* atom);
    Arg(const std::string& atom);
    Arg(long long number);
    Arg(int number) : Arg(static_cast<long long>(number)) {}
    const std::string& text() const noexcept { return text_; }

private:
    std::string text_;
};

/// A condition under construction (Reiter's connectives over atoms).
class Condition {
public:
    explicit Condition(std::string text) : text_(std::move(text)) {}
    const std::string& text() const noexcept { return text_; }

private:
    std::string text_;
};

/// A program under construction.
class Expr {
public:
    explicit Expr(std::string text) : text_(std::move(text)) {}
    const std::string& text() const noexcept { return text_; }

private:
    std::string text_;
};

/// A fluent, defined fluent or domain predicate: atom("on", {"r1", "o2"}).
Condition atom(const std::string& name, const std::vector<Arg>& args = {});
Condition neg(const Condition& c);
Condition all_of(std::initializer_list<Condition> cs);  ///< &
Condition any_of(std::initializer_list<Condition> cs);  ///< v
Condition implies(const Condition& a, const Condition& b);
Condition iff(const Condition& a, const Condition& b);
Condition some(const std::string& variable, const Condition& c);
Condition all(const std::string& variable, const Condition& c);

/// A binder's name, as an argument of construct(): the variable of pi.
struct Binder {
    std::string name;
};

/// An argument of construct(): a program, a list of programs, a condition
/// or a binder.
class Part {
public:
    Part(const Expr& program);
    Part(const std::vector<Expr>& programs);
    Part(const Condition& condition);
    Part(const Binder& binder);
    const std::string& text() const noexcept { return text_; }

private:
    std::string text_;
};

/// Any construct of golem's construct table, by name, with its arguments
/// in the table's order: construct("star", {body}).  Whether the name and
/// the kinds of arguments fit is checked when the program is read (a
/// construct added to the table needs nothing new here).  The builders
/// below are this, named.
Expr construct(const std::string& name, std::initializer_list<Part> parts);

Expr nil();
/// A primitive action: action("move", {"r1", "o2"}).
Expr action(const std::string& name, const std::vector<Arg>& args = {});
/// A procedure call: call("tower"), call("clear_all", {"b"}).
Expr call(const std::string& name, const std::vector<Arg>& args = {});
Expr test(const Condition& c);                          ///< ?(C)
Expr seq(std::initializer_list<Expr> steps);            ///< P1 : P2 : ...
Expr choice(std::initializer_list<Expr> branches);      ///< (P1 | P2 | ...)
Expr pi(const std::string& variable, const Expr& body);
Expr star(const Expr& body);
Expr if_then_else(const Condition& c, const Expr& then_part, const Expr& else_part);
Expr while_loop(const Condition& c, const Expr& body);
/// ConGolog's concurrency: the branches interleave, the first's steps first.
Expr conc(const Expr& first, const Expr& second);
/// Prioritized concurrency: `second` steps only when `first` cannot.
Expr pconc(const Expr& first, const Expr& second);
/// Iterated concurrency: any number of copies of `body`, concurrently.
Expr iconc(const Expr& body);
/// ConGolog's interrupt: whenever `c` holds, do `body` (never terminates).
Expr interrupt(const Condition& c, const Expr& body);
/// The interrupt with a variable: for a value of `variable` for which `c`
/// holds, do `body`.
Expr interrupt(const std::string& variable, const Condition& c, const Expr& body);
/// IndiGolog's list of interrupts, the first of highest priority.
Expr prioritized_interrupts(const std::vector<Expr>& interrupts);
/// IndiGolog's search block: a step of `body` only where the rest of
/// `body` still terminates; the monitor guards it (docs/design.md).
Expr search(const Expr& body);

/// The program, read and checked against its domain as Program::parse
/// does (throws ProgramError for unknown actions or procedures).
Program program(const Domain& domain, const Expr& expr);
/// The exogenous program (the world's actions), checked as
/// Program::parse_exogenous does (throws ExogenousError).
Program exogenous_program(const Domain& domain, const Expr& expr);

}  // namespace build
}  // namespace golem
