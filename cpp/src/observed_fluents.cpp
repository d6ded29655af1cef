#include "golem/observed_fluents.hpp"

#include <mutex>
#include <optional>

#include "golem/error.hpp"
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

}  // namespace

struct ObservedFluents::Reported {
    std::mutex mutex;
    std::optional<std::vector<std::string>> readings;
};

ObservedFluents::~ObservedFluents() = default;

ObservedFluents::ObservedFluents(std::vector<std::string> fluents, Sensor sensor)
    : sensor_(std::move(sensor)), reported_(std::make_unique<Reported>()) {
    for (const auto& f : fluents) fluents_.push_back(indicator(f));
}

void ObservedFluents::report(std::vector<std::string> true_atoms) {
    std::lock_guard<std::mutex> lock(reported_->mutex);
    reported_->readings = std::move(true_atoms);
}

Program ObservedFluents::next(const Domain& domain, const Situation& situation, std::size_t) {
    std::optional<std::vector<std::string>> readings;
    if (sensor_) {
        readings = sensor_();
    } else {
        std::lock_guard<std::mutex> lock(reported_->mutex);
        readings.swap(reported_->readings);
    }
    if (!readings) return Program::no_op(domain);

    // The observed fluents: all of the domain's, or those named
    std::vector<detail::In> named;
    for (const auto& [name, arity] : fluents_)
        named.push_back(detail::In::compound("/", {detail::In::atom(name), detail::In::integer(static_cast<long long>(arity))}));
    std::optional<detail::Call> all;
    if (fluents_.empty()) all.emplace("golem_primitive_fluents", std::initializer_list<detail::In>{detail::In::atom(domain.module())});
    const detail::In observed = all ? detail::In::ref(all->out()) : detail::In::list(std::move(named));
    // The readings, read as atoms of the domain
    std::optional<detail::Call> atoms;
    try {
        atoms.emplace("golem_read_atoms", std::initializer_list<detail::In>{detail::In::texts(*readings), detail::In::atom(domain.module())});
    } catch (const ProgramError& e) {
        throw ExogenousError(std::string("sensed values: ") + e.what());
    }
    // The fictitious actions that explain the difference
    const detail::Call explain("golem_discrepancies",
                               {detail::Access::term(situation), detail::In::ref(atoms->out()), observed, detail::Access::context(situation)});
    return Program::from_term(domain, detail::record(explain.out()), ProgramRole::Exogenous);
}

}  // namespace golem
