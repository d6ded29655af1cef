// A Prolog term owned by C++: a copy that outlives the query that made
// it, so programs, situations and actions can be kept between steps, and
// taken apart without parsing text.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace golem {

namespace detail {
struct Access;
}

/// An immutable copy of a Prolog term (a Prolog record), cheap to copy.
class Term {
public:
    /// The atom `nil` (the empty program).
    Term();

    /// What a term is.
    enum class Kind { Atom, Integer, Float, String, Compound, Variable };
    Kind kind() const;
    /// An atom's name, or a compound's functor name ("go" for go(o4));
    /// empty for numbers, strings and variables.
    std::string name() const;
    /// A compound's number of arguments; 0 for anything else.
    std::size_t arity() const;
    /// A compound's arguments, in order; empty for anything else.
    std::vector<Term> arguments() const;
    /// The value of an integer term (nothing for any other term, or one
    /// too large for long long).
    std::optional<long long> integer() const;
    /// The value of an integer or float term.
    std::optional<double> number() const;
    /// The text of an atom or string term.
    std::optional<std::string> text() const;

    /// The term as Prolog's writeq writes it (e.g. `moveToTable(r2)`).
    std::string to_string() const;

    /// Structural equality (Prolog's ==; variables compare by identity
    /// within one term only, so terms with variables are never equal).
    friend bool operator==(const Term& a, const Term& b);
    friend bool operator!=(const Term& a, const Term& b) { return !(a == b); }

private:
    friend struct detail::Access;
    struct Record;
    explicit Term(std::shared_ptr<const Record> record) : record_(std::move(record)) {}
    std::shared_ptr<const Record> record_;
};

}  // namespace golem
