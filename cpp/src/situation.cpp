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

std::string Situation::to_string() const { return do_term().to_string(); }

bool Situation::holds(const std::string& condition) const {
    return Call("golem_holds_text", {In::text(condition), situation_, context_}, 0, Determinism::Semidet).succeeded();
}

std::vector<std::string> Situation::fluent_atoms(const std::string& name, std::size_t arity) const {
    const Call atoms("golem_fluent_atoms",
                     {In::atom(name), In::integer(static_cast<long long>(arity)), situation_, context_});
    return detail::writeqs(atoms.out());
}

std::vector<Term> Situation::possible_actions(Actor actor) const {
    const Call possible("golem_possible_actions",
                        {situation_, In::atom(actor == Actor::Robot ? "robot" : "exogenous"), context_});
    return detail::records(possible.out());
}

std::optional<Situation> Situation::after(const Term& action) const {
    const Call successor("golem_successor", {situation_, action, context_}, 1, Determinism::Semidet);
    if (!successor.succeeded()) return std::nullopt;
    return detail::Access::situation(detail::record(successor.out()), context_);
}

}  // namespace golem
