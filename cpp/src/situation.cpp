#include "golem/situation.hpp"

#include "golem/error.hpp"
#include "golem/runtime.hpp"
#include "prolog.hpp"

namespace golem {

std::vector<std::string> Situation::actions() const {
    Runtime::instance();
    detail::Frame frame;
    detail::Args a(3);
    detail::put_term(a[0], situation_);
    detail::put_term(a[2], context_);
    static predicate_t list = detail::predicate("golem_embedding", "golem_situation_actions", 3);
    detail::call_det(list, a.base(), "listing a situation's actions");
    std::vector<std::string> actions;
    detail::for_each_element(a[1], [&](term_t action) { actions.push_back(detail::writeq(action)); });
    return actions;
}

Term Situation::do_term() const {
    Runtime::instance();
    detail::Frame frame;
    detail::Args a(3);
    detail::put_term(a[0], situation_);
    detail::put_term(a[2], context_);
    static predicate_t term = detail::predicate("golem_embedding", "golem_situation_term", 3);
    detail::call_det(term, a.base(), "writing a situation");
    return detail::record(a[1]);
}

std::string Situation::to_string() const { return do_term().to_string(); }

bool Situation::holds(const std::string& condition) const {
    Runtime::instance();
    detail::Frame frame;
    detail::Args a(3);
    detail::put_string(a[0], condition);
    detail::put_term(a[1], situation_);
    detail::put_term(a[2], context_);
    static predicate_t holds = detail::predicate("golem_embedding", "golem_holds_text", 3);
    return detail::call_once(holds, a.base());
}

}  // namespace golem

namespace golem {

std::vector<std::string> Situation::fluent_atoms(const std::string& name, std::size_t arity) const {
    Runtime::instance();
    detail::Frame frame;
    detail::Args a(5);
    detail::put_atom(a[0], name);
    if (!PL_put_int64(a[1], static_cast<int64_t>(arity))) throw PrologError("cannot pass an arity to Prolog");
    detail::put_term(a[2], situation_);
    detail::put_term(a[4], context_);
    static predicate_t atoms = detail::predicate("golem_embedding", "golem_fluent_atoms", 5);
    detail::call_det(atoms, a.base(), "listing a fluent's atoms");
    std::vector<std::string> out;
    detail::for_each_element(a[3], [&](term_t atom) { out.push_back(detail::writeq(atom)); });
    return out;
}

std::vector<Term> Situation::possible_actions(Actor actor) const {
    Runtime::instance();
    detail::Frame frame;
    detail::Args a(4);
    detail::put_term(a[0], situation_);
    detail::put_atom(a[1], actor == Actor::Robot ? "robot" : "exogenous");
    detail::put_term(a[3], context_);
    static predicate_t possible = detail::predicate("golem_embedding", "golem_possible_actions", 4);
    detail::call_det(possible, a.base(), "listing possible actions");
    std::vector<Term> actions;
    detail::for_each_element(a[2], [&](term_t action) { actions.push_back(detail::record(action)); });
    return actions;
}

std::optional<Situation> Situation::after(const Term& action) const {
    Runtime::instance();
    detail::Frame frame;
    detail::Args a(4);
    detail::put_term(a[0], situation_);
    detail::put_term(a[1], action);
    detail::put_term(a[3], context_);
    static predicate_t successor = detail::predicate("golem_embedding", "golem_successor", 4);
    if (!detail::call_once(successor, a.base())) return std::nullopt;
    return Situation(detail::record(a[2]), context_);
}

}  // namespace golem
