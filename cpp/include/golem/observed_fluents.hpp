// Exogenous events inferred from sensed fluent values (footnote 7).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "golem/exogenous.hpp"

namespace golem {

/// Footnote 7 of the paper: the robot senses fluent values, not action
/// occurrences.  The application reports which atoms of the observed
/// fluents are true in the world (for example the true state of a
/// simulator); at each monitor call the source compares them with the
/// robot's model and turns each discrepancy into a fictitious exogenous
/// action sensed(Atom, true|false) that explains it.  The rest of the
/// monitor is unchanged: a discrepancy that matters is recovered from.
class ObservedFluents : public ExogenousSource {
public:
    /// What the sensors say: every true atom of the observed fluents,
    /// in program syntax ("on(r1,o2)").  Atoms not listed are false.
    using Sensor = std::function<std::vector<std::string>()>;

    /// Observes `fluents` ("on/2", arity without the situation), or every
    /// primitive fluent of the domain when empty.  With a sensor, it is
    /// asked at each monitor call; without, report() gives the readings.
    /// Throws UsageError for a fluent not written name/arity.
    explicit ObservedFluents(std::vector<std::string> fluents = {}, Sensor sensor = nullptr);
    ~ObservedFluents() override;
    ObservedFluents(const ObservedFluents&) = delete;
    ObservedFluents& operator=(const ObservedFluents&) = delete;

    /// Gives the latest readings (thread-safe); they are used at the next
    /// monitor call, and a call with no new readings sees nothing happen.
    void report(std::vector<std::string> true_atoms);

    /// Throws ExogenousError when a reading is not a ground atom of a
    /// fluent of the domain.
    Program next(const Domain& domain, const Situation& situation, std::size_t step_number) override;

private:
    std::vector<std::pair<std::string, std::size_t>> fluents_;  // name, arity
    Sensor sensor_;
    struct Reported;  // the latest readings, under a lock
    std::unique_ptr<Reported> reported_;
};

}  // namespace golem
