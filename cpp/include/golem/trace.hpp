// The two traces of the CLI as observers: the paper's text and JSONL.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

#include "golem/observer.hpp"

namespace golem {

/// How many of a situation's newest actions a step of a trace prints by
/// default; a longer one is abbreviated (its start and end always print
/// in full), so that a trace of a long run grows linearly.
inline constexpr std::size_t kTraceSituationLimit = 100;

/// Prints what the paper's Section 5.2 trace prints: "Program state =",
/// "Current situation:", the exogenous prompt and program, "Start
/// recovering...", "New program =", and a last line on how it ended.
class TextTrace : public Observer {
public:
    /// With echo_exogenous, the prompt and each exogenous program are
    /// printed too (for sources that do not show them themselves).  A
    /// step's "Current situation:" shows its last `situation_limit` actions
    /// (Situation::to_string(limit); 0: all); the final one shows all.
    TextTrace(std::ostream& out, bool echo_exogenous, std::size_t situation_limit = kTraceSituationLimit)
        : out_(out), echo_(echo_exogenous), situation_limit_(situation_limit) {}
    void on_step(const Step& step) override;
    void on_action_failed(const Step& step, const ActionFailure& failure) override;
    void on_exogenous(const Step& step, const ExogenousReport& report) override;
    void on_end(const Outcome& outcome) override;

private:
    std::ostream& out_;
    bool echo_;
    std::size_t situation_limit_;
};

/// One JSON object per line, flushed as it happens (docs/design.md, "The run
/// contract"): start, step, exogenous, recovery and end events.
class JsonlTrace : public Observer {
public:
    /// `domain_name` is what the start event reports as the domain, and
    /// `source` what it reports as the exogenous source.  A step event
    /// lists the last `situation_limit` actions of its situation (0: all)
    /// and says how many it left out; the end event lists all.
    JsonlTrace(std::ostream& out, std::string domain_name, std::string source = "",
               std::size_t situation_limit = kTraceSituationLimit)
        : out_(out),
          domain_name_(std::move(domain_name)),
          source_(std::move(source)),
          situation_limit_(situation_limit) {}
    void on_start(const Monitor& monitor) override;
    void on_step(const Step& step) override;
    void on_action_failed(const Step& step, const ActionFailure& failure) override;
    void on_exogenous(const Step& step, const ExogenousReport& report) override;
    void on_recovery(const Step& step, const ExogenousReport& report) override;
    void on_end(const Outcome& outcome) override;

private:
    std::ostream& out_;
    std::string domain_name_;
    std::string source_;
    std::size_t situation_limit_;
};

}  // namespace golem
