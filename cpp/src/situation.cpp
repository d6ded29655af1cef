#include "golem/situation.hpp"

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
