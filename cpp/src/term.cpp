#include "golem/term.hpp"

#include "golem/runtime.hpp"
#include "prolog.hpp"

namespace golem {

namespace {
Term nil_term() {
    Runtime::instance();
    detail::Frame frame;
    term_t t = PL_new_term_ref();
    detail::put_atom(t, "nil");
    return detail::record(t);
}
}  // namespace

Term::Term() : record_(nil_term().record()) {}

std::string Term::to_string() const {
    Runtime::instance();
    detail::Frame frame;
    term_t t = PL_new_term_ref();
    detail::put_term(t, *this);
    return detail::writeq(t);
}

bool operator==(const Term& a, const Term& b) {
    if (a.record_ == b.record_) return true;
    Runtime::instance();
    detail::Frame frame;
    detail::Args t(2);
    detail::put_term(t[0], a);
    detail::put_term(t[1], b);
    return PL_compare(t[0], t[1]) == 0;
}

}  // namespace golem
