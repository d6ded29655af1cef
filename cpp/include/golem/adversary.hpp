// A seeded, reproducible malicious agent that disturbs the world.
#pragma once

#include <cstdint>
#include <random>

#include "golem/exogenous.hpp"

namespace golem {

/// After each step, with probability `rate`, does an exogenous program of
/// 1 to `max_length` actions drawn from the domain's exogenous actions,
/// each possible where it is done.  The same seed, domain, program and
/// options give the same run (std::mt19937_64's output is fixed by the
/// C++ standard, and it is mapped to choices without library
/// distributions).
class RandomAdversary : public ExogenousSource {
public:
    /// The longest program it may be asked to make (each is built in
    /// memory before it happens).
    static constexpr std::size_t kMaxLength = 1000;
    /// Throws UsageError for a rate outside [0, 1] or a max_length of 0
    /// or above kMaxLength.
    RandomAdversary(std::uint64_t seed, double rate, std::size_t max_length);
    Program next(const Domain& domain, const Situation& situation, std::size_t step_number) override;

private:
    double uniform();                    // in [0, 1)
    std::size_t below(std::size_t n);    // in [0, n)
    std::mt19937_64 random_;
    double rate_;
    std::size_t max_length_;
};

}  // namespace golem
