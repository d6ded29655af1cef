// A Golog program of a domain: read from the paper's syntax, checked
// against the domain before it runs, printable as the paper prints it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "golem/domain.hpp"
#include "golem/term.hpp"

namespace golem {

/// Who a program is for: the robot (primitive actions and procedures)
/// or the outside world (exogenous actions, or noOp for nothing).
enum class ProgramRole { Robot, Exogenous };

/// A checked program of a domain.  Cheap to copy.
class Program {
public:
    /// Reads a robot program in the paper's syntax, e.g.
    /// "tower : ?(goal)".  Throws ProgramError on a syntax error, an
    /// unknown action or procedure, a wrong arity, or a condition that
    /// is neither a fluent nor a predicate of the domain.
    static Program parse(const Domain& domain, std::string_view text);

    /// Reads an exogenous program ("noOp" for none).  Throws
    /// ExogenousError for the same problems as parse().
    static Program parse_exogenous(const Domain& domain, std::string_view text);

    /// The exogenous program that says nothing happened.
    static Program no_op(const Domain& domain);

    /// The exogenous programs one after the other, as one exogenous
    /// program (noOp when there are none; noOps are left out).
    static Program sequence(const Domain& domain, const std::vector<Program>& programs);

    /// Checks a term (for example one built in Prolog) as a program.
    static Program from_term(const Domain& domain, const Term& term, ProgramRole role);

    const Domain& domain() const noexcept { return domain_; }
    const Term& term() const noexcept { return term_; }
    ProgramRole role() const noexcept { return role_; }
    /// True for the exogenous program noOp.
    bool is_no_op() const;

    /// As writeq writes it: "(nil:move(m2,e1)):?(goal)".
    std::string to_string() const;
    /// In the paper's layout: "(nil : move(m2,e1)) : ?(goal)".
    std::string paper_text() const;

    friend bool operator==(const Program& a, const Program& b) { return a.term_ == b.term_; }
    friend bool operator!=(const Program& a, const Program& b) { return !(a == b); }

private:
    Program(Domain domain, Term term, ProgramRole role)
        : domain_(std::move(domain)), term_(std::move(term)), role_(role) {}
    friend struct detail::Access;
    Domain domain_;
    Term term_;
    ProgramRole role_;
};

}  // namespace golem
