#include "golem/adversary.hpp"

#include "golem/error.hpp"
#include "golem/program.hpp"

namespace golem {

RandomAdversary::RandomAdversary(std::uint64_t seed, double rate, std::size_t max_length)
    : random_(seed), rate_(rate), max_length_(max_length) {
    if (!(rate >= 0.0 && rate <= 1.0)) throw UsageError("the adversary's rate must be between 0 and 1");
    if (max_length == 0) throw UsageError("the adversary's programs need at least one action");
    if (max_length > kMaxLength)
        throw UsageError("the adversary's programs may have at most " + std::to_string(kMaxLength) + " actions");
}

double RandomAdversary::uniform() { return static_cast<double>(random_() >> 11) * 0x1.0p-53; }

std::size_t RandomAdversary::below(std::size_t n) {
    return static_cast<std::size_t>((static_cast<unsigned __int128>(random_()) * n) >> 64);
}

Program RandomAdversary::next(const Domain& domain, const Situation& situation, std::size_t) {
    if (uniform() >= rate_) return Program::no_op(domain);
    const std::size_t length = 1 + below(max_length_);
    std::vector<Program> actions;
    Situation now = situation;
    for (std::size_t i = 0; i < length; ++i) {
        const std::vector<Term> possible = now.possible_actions(Situation::Actor::World);
        if (possible.empty()) break;
        const Term& chosen = possible[below(possible.size())];
        now = *now.after(chosen);
        actions.push_back(Program::from_term(domain, chosen, ProgramRole::Exogenous));
    }
    return Program::sequence(domain, actions);
}

}  // namespace golem
