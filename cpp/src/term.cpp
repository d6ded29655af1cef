#include "golem/term.hpp"

#include "golem/error.hpp"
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

/// The term, put in a frame of its own, for looking at.
class Looked {
public:
    explicit Looked(const Term& term) : t_(PL_new_term_ref()) { detail::put_term(t_, term); }
    term_t operator*() const { return t_; }

private:
    bool started_ = (Runtime::instance(), true);  // Prolog runs before the frame opens
    detail::Frame frame_;
    term_t t_;
};

/// An atom's name (UTF-8).
std::string atom_name(atom_t name) {
    term_t t = PL_new_term_ref();
    PL_put_atom(t, name);
    return detail::text_of(t);
}

}  // namespace

Term::Term() : record_(nil_term().record_) {}

Term::Kind Term::kind() const {
    const Looked t(*this);
    switch (PL_term_type(*t)) {
        case PL_VARIABLE: return Kind::Variable;
        case PL_ATOM:
        case PL_NIL: return Kind::Atom;
        case PL_INTEGER: return Kind::Integer;
        case PL_RATIONAL:
        case PL_FLOAT: return Kind::Float;
        case PL_STRING: return Kind::String;
        default: return Kind::Compound;  // compounds, lists, dicts
    }
}

std::string Term::name() const {
    const Looked t(*this);
    atom_t name = 0;
    size_t arity = 0;
    if (PL_get_atom(*t, &name) || PL_get_name_arity(*t, &name, &arity)) return atom_name(name);
    return {};
}

std::size_t Term::arity() const {
    const Looked t(*this);
    atom_t name = 0;
    size_t arity = 0;
    return PL_is_compound(*t) && PL_get_name_arity(*t, &name, &arity) ? arity : 0;
}

std::vector<Term> Term::arguments() const {
    const Looked t(*this);
    std::vector<Term> out;
    atom_t name = 0;
    size_t arity = 0;
    if (!PL_is_compound(*t) || !PL_get_name_arity(*t, &name, &arity)) return out;
    term_t a = PL_new_term_ref();
    for (size_t i = 1; i <= arity; ++i) {
        _PL_get_arg(i, *t, a);
        out.push_back(detail::record(a));
    }
    return out;
}

std::optional<long long> Term::integer() const {
    const Looked t(*this);
    int64_t v = 0;
    if (PL_is_integer(*t) && PL_get_int64(*t, &v)) return static_cast<long long>(v);
    return std::nullopt;
}

std::optional<double> Term::number() const {
    const Looked t(*this);
    double v = 0;
    if (PL_is_number(*t) && PL_get_float(*t, &v)) return v;
    return std::nullopt;
}

std::optional<std::string> Term::text() const {
    const Looked t(*this);
    if (!PL_is_atom(*t) && !PL_is_string(*t)) return std::nullopt;
    return detail::text_of(*t);
}

std::string Term::to_string() const {
    const Looked t(*this);
    return detail::writeq(*t);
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
