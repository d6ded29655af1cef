#include "golem/observed_fluents.hpp"

#include "golem/error.hpp"
#include "golem/runtime.hpp"
#include "prolog.hpp"

namespace golem {

namespace {

/// "on/2" -> {"on", 2}.
std::pair<std::string, std::size_t> indicator(const std::string& text) {
    const auto slash = text.rfind('/');
    const auto bad = [&] { return UsageError("observed fluents are written name/arity, not \"" + text + "\""); };
    if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) throw bad();
    const std::string digits = text.substr(slash + 1);
    if (digits.find_first_not_of("0123456789") != std::string::npos) throw bad();
    return {text.substr(0, slash), static_cast<std::size_t>(std::stoul(digits))};
}

void put_indicator(term_t t, const std::pair<std::string, std::size_t>& fluent) {
    term_t name = PL_new_term_ref();
    term_t count = PL_new_term_ref();
    detail::put_atom(name, fluent.first);
    if (!PL_put_int64(count, static_cast<int64_t>(fluent.second)) ||
        !PL_cons_functor(t, PL_new_functor(PL_new_atom("/"), 2), name, count))
        throw PrologError("cannot build a fluent indicator");
}

}  // namespace

ObservedFluents::ObservedFluents(std::vector<std::string> fluents, Sensor sensor) : sensor_(std::move(sensor)) {
    for (const auto& f : fluents) fluents_.push_back(indicator(f));
}

void ObservedFluents::report(std::vector<std::string> true_atoms) {
    std::lock_guard<std::mutex> lock(mutex_);
    reported_ = std::move(true_atoms);
}

Program ObservedFluents::next(const Domain& domain, const Situation& situation, std::size_t) {
    std::optional<std::vector<std::string>> readings;
    if (sensor_) {
        readings = sensor_();
    } else {
        std::lock_guard<std::mutex> lock(mutex_);
        readings.swap(reported_);
    }
    if (!readings) return Program::no_op(domain);

    Runtime::instance();
    detail::Frame frame;
    // The observed fluents
    detail::Args observed(2);
    if (fluents_.empty()) {
        detail::put_atom(observed[0], domain.module());
        static predicate_t all = detail::predicate("golem_embedding", "golem_primitive_fluents", 2);
        detail::call_det(all, observed.base(), "listing the domain's fluents");
    } else {
        PL_put_nil(observed[1]);
        term_t indicator = PL_new_term_ref();
        for (auto f = fluents_.rbegin(); f != fluents_.rend(); ++f) {
            put_indicator(indicator, *f);
            if (!PL_cons_list(observed[1], indicator, observed[1])) throw PrologError("cannot build a list");
        }
    }
    // The readings, read as atoms of the domain
    detail::Args atoms(3);
    PL_put_nil(atoms[0]);
    term_t text = PL_new_term_ref();
    for (auto r = readings->rbegin(); r != readings->rend(); ++r) {
        detail::put_string(text, *r);
        if (!PL_cons_list(atoms[0], text, atoms[0])) throw PrologError("cannot build a list");
    }
    detail::put_atom(atoms[1], domain.module());
    static predicate_t read = detail::predicate("golem_embedding", "golem_read_atoms", 3);
    try {
        detail::call_det(read, atoms.base(), "reading sensed atoms");
    } catch (const ProgramError& e) {
        throw ExogenousError(std::string("sensed values: ") + e.what());
    }
    // The fictitious actions that explain the difference
    detail::Args a(5);
    detail::put_term(a[0], situation.term());
    if (!PL_put_term(a[1], atoms[2]) || !PL_put_term(a[2], observed[1]))
        throw PrologError("cannot pass sensed values to Prolog");
    detail::put_term(a[4], situation.context());
    static predicate_t explain = detail::predicate("golem_embedding", "golem_discrepancies", 5);
    detail::call_det(explain, a.base(), "comparing sensed values with the model");
    return Program::from_term(domain, detail::record(a[3]), ProgramRole::Exogenous);
}

}  // namespace golem
