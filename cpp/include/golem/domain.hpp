// A loaded domain file: the world's actions, preconditions, fluents,
// procedures and initial situation, in a Prolog module of its own.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace golem {

class Program;

/// How a domain file is loaded.
struct LoadOptions {
    /// false (the default): the domain contract.  The file is read as data
    /// first; a query, conditional compilation, a module declaration, a
    /// directive or library outside the contract, a clause for another
    /// module or a loading hook is refused, and every clause body must be
    /// proven safe by SWI-Prolog's library(sandbox) (docs/robustness.md,
    /// "Threat model").  true: a domain its user trusts loads as Prolog
    /// loads it, and may run any code.
    bool trusted = false;
};

/// A domain loaded from a plain Prolog file (see docs/design.md, "The domain
/// file").  Each file is loaded once per process into its own module, so
/// two domains never see each other's predicates; loading the same file
/// again returns the same domain.  Cheap to copy.
class Domain {
public:
    /// Loads and checks the domain in `file`.  Throws LoadError naming
    /// the file and line of the first problem.
    static Domain load(const std::filesystem::path& file, LoadOptions options = {});

    /// The file it was loaded from (absolute).
    const std::filesystem::path& file() const noexcept;
    /// The Prolog module holding its clauses.
    const std::string& module() const noexcept;
    /// Warnings SWI-Prolog gave while loading (file:line: text).
    const std::vector<std::string>& warnings() const noexcept;
    /// The domain's default_program/1, if it declares one.
    std::optional<Program> default_program() const;
    /// What the domain declares, in one line: its actions by name and
    /// arity, its exogenous actions, how many fluents and procedures.
    std::string summary() const;
    /// How a run report draws the world: the domain's drawing/1 facts as
    /// written, such as "towers(on,ontable)" (docs/design.md, "How a run
    /// is drawn"); empty when it declares none.
    std::vector<std::string> drawings() const;
    /// Why the native evaluator cannot run this domain (which fluent's
    /// axiom, and why), or nothing when it can.  Such a domain runs with
    /// Evaluator::Regression.
    const std::optional<std::string>& native_problem() const noexcept;

    friend bool operator==(const Domain& a, const Domain& b) { return a.data_ == b.data_; }
    friend bool operator!=(const Domain& a, const Domain& b) { return !(a == b); }

private:
    struct Data;
    explicit Domain(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
    std::shared_ptr<const Data> data_;
};

}  // namespace golem
