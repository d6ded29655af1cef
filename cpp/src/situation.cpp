#include "golem/situation.hpp"

#include "golem/error.hpp"
#include "prolog.hpp"

namespace golem {

using detail::Call;
using detail::Determinism;
using detail::In;

std::vector<Term> Situation::actions() const {
    const Call list("golem_situation_actions", {situation_, context_});
    return detail::records(list.out());
}

Term Situation::do_term() const {
    const Call term("golem_situation_term", {situation_, context_});
    return detail::record(term.out());
}

std::size_t Situation::length() const { return recent(0).earlier; }

Situation::Recent Situation::recent(std::size_t limit) const {
    const Call recent("golem_situation_recent", {situation_, In::integer(static_cast<long long>(limit)), context_}, 2);
    Recent out{detail::records(recent.out(0)), 0};
    const Term length = detail::record(recent.out(1));
    out.earlier = static_cast<std::size_t>(length.integer().value_or(0)) - out.actions.size();
    return out;
}

std::string Situation::to_string() const { return to_string(0); }

std::string Situation::to_string(std::size_t limit) const {
    const Call text("golem_situation_text", {situation_, In::integer(static_cast<long long>(limit)), context_});
    return detail::text_of(text.out());
}

bool Situation::holds(const std::string& condition) const {
    return Call("golem_holds_text", {In::text(condition), situation_, context_}, 0, Determinism::Semidet).succeeded();
}

std::vector<std::string> Situation::fluent_atoms(const std::string& name, std::size_t arity) const {
    const Call atoms("golem_fluent_atoms",
                     {In::atom(name), In::integer(static_cast<long long>(arity)), situation_, context_});
    return detail::writeqs(atoms.out());
}

std::vector<std::string> Situation::world() const {
    const Call atoms("golem_world_atoms", {situation_, context_});
    return detail::writeqs(atoms.out());
}

std::vector<Term> Situation::possible_actions(Actor actor) const {
    const Call possible("golem_possible_actions",
                        {situation_, In::atom(actor == Actor::Robot ? "robot" : "exogenous"), context_});
    return detail::records(possible.out());
}

std::optional<std::string> Situation::why_impossible(const Program& exogenous) const {
    const Call why("golem_exogenous_impossibility", {exogenous.term(), situation_, context_}, 1, Determinism::Semidet);
    if (!why.succeeded()) return std::nullopt;
    return detail::text_of(why.out());
}

std::optional<Situation> Situation::after(const Term& action) const {
    const Call successor("golem_successor", {situation_, action, context_}, 1, Determinism::Semidet);
    if (!successor.succeeded()) return std::nullopt;
    return detail::Access::situation(detail::record(successor.out()), context_);
}

}  // namespace golem
