// A Prolog term owned by C++: a copy that outlives the query that made
// it, so programs, situations and actions can be kept between steps.
#pragma once

#include <memory>
#include <string>

namespace golem {

/// An immutable copy of a Prolog term (a Prolog record), cheap to copy.
class Term {
public:
    /// The atom `nil` (the empty program).
    Term();

    /// The term as Prolog's writeq writes it (e.g. `moveToTable(r2)`).
    std::string to_string() const;

    /// Structural equality (Prolog's ==; variables compare by identity
    /// within one term only, so terms with variables are never equal).
    friend bool operator==(const Term& a, const Term& b);
    friend bool operator!=(const Term& a, const Term& b) { return !(a == b); }

    /// Internal: the record behind the term.
    struct Record;
    explicit Term(std::shared_ptr<const Record> record) : record_(std::move(record)) {}
    const std::shared_ptr<const Record>& record() const noexcept { return record_; }

private:
    std::shared_ptr<const Record> record_;
};

}  // namespace golem
