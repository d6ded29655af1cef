// The CLI's traces as observers: the paper's text, readable steps, and
// JSONL.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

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
    /// With the world: the start event carries the initial world (the
    /// true fluent atoms), each step and exogenous event the atoms it
    /// `added` and `removed`, each step who acted (`by`: robot or
    /// recovery), each step and the end event who did each action of its
    /// situation (`situation_by`), and the end event the final world.
    void with_world(bool world) { world_ = world; }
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
    bool world_ = false;
    std::vector<std::string> last_world_;
    std::vector<Term> plan_ahead_;  // a recovery's actions not yet taken
    std::vector<const char*> actors_;  // who did each action of the situation: robot, recovery or world
};

/// A trace for people: numbered steps with who acted (robot, world or
/// recovery), the atoms each step and disturbance made true (+) or false
/// (-), and a closing summary (status, steps, disturbances, recoveries
/// with their plans, the world at the end).  With `summary_only`, the
/// summary alone.
class StepsTrace : public Observer {
public:
    explicit StepsTrace(std::ostream& out, bool summary_only = false) : out_(out), summary_only_(summary_only) {}
    void on_start(const Monitor& monitor) override;
    void on_step(const Step& step) override;
    void on_action_failed(const Step& step, const ActionFailure& failure) override;
    void on_exogenous(const Step& step, const ExogenousReport& report) override;
    void on_end(const Outcome& outcome) override;

private:
    std::ostream& out_;
    bool summary_only_;
    std::vector<std::string> last_world_;
    std::vector<Term> plan_ahead_;
    std::size_t disturbances_ = 0;
    std::vector<std::vector<Term>> plans_;
};

}  // namespace golem
