// A situation of a monitored run: the history of actions from s0, as
// the fluent evaluator holds it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "golem/term.hpp"

namespace golem {

class Program;

/// A situation (a history of actions from s0).  Cheap to copy.
class Situation {
public:
    /// The actions from s0 on, oldest first (Term::to_string writes one
    /// as writeq does).
    std::vector<Term> actions() const;
    /// How many actions the history has.
    std::size_t length() const;
    /// The newest actions of a history (at most `limit` of them, oldest
    /// first), and how many came before them; without reading the whole
    /// history, so a trace of a long run stays linear.
    struct Recent {
        std::vector<Term> actions;
        std::size_t earlier = 0;
    };
    Recent recent(std::size_t limit) const;
    /// As the paper prints it: "do(move(i2,o3),do(move(f,n),s0))".  Any
    /// length prints (the text is built without recursion).
    std::string to_string() const;
    /// The paper's form of the last `limit` actions; when there are more,
    /// "[N earlier actions]" stands where s0 would, e.g.
    /// "do(tick,do(tick,[49998 earlier actions]))".  0: no limit.
    std::string to_string(std::size_t limit) const;
    /// The situation as a do(A, S) term.
    Term do_term() const;
    /// Whether Condition (in program syntax, e.g. "on(r1, o2)") holds
    /// here.  Throws ProgramError when it is not a condition of the
    /// domain.
    bool holds(const std::string& condition) const;
    /// The ground atoms of the primitive fluent `name`/`arity` (arity
    /// without the situation) true here, in the order the domain's
    /// axioms give them, as writeq writes them.
    std::vector<std::string> fluent_atoms(const std::string& name, std::size_t arity) const;
    /// The world here: the true atoms of every primitive fluent, as
    /// writeq writes them (fluents in declaration order).
    std::vector<std::string> world() const;

    /// Which actions the robot (primitive actions) or the world
    /// (exogenous actions) could do here, each once, in the domain's order.
    enum class Actor { Robot, World };
    std::vector<Term> possible_actions(Actor actor) const;
    /// do(action, this situation), or nothing when the action is not
    /// possible here.
    std::optional<Situation> after(const Term& action) const;
    /// Why the exogenous program could not have happened here (the first
    /// action that is not possible, and the condition of its precondition
    /// that fails), or nothing when it could.
    std::optional<std::string> why_impossible(const Program& exogenous) const;

    friend bool operator==(const Situation& a, const Situation& b) { return a.situation_ == b.situation_; }
    friend bool operator!=(const Situation& a, const Situation& b) { return !(a == b); }

private:
    friend struct detail::Access;
    // The evaluator's representation of the situation, and the monitor's
    // context that reads it.
    Situation(Term situation, Term context) : situation_(std::move(situation)), context_(std::move(context)) {}
    Term situation_;
    Term context_;
};

}  // namespace golem
