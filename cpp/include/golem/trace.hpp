// The two traces of the CLI as observers: the paper's text and JSONL.
#pragma once

#include <iosfwd>
#include <string>

#include "golem/observer.hpp"

namespace golem {

/// Prints what the paper's Section 5.2 trace prints: "Program state =",
/// "Current situation:", the exogenous prompt and program, "Start
/// recovering...", "New program =", and a last line on how it ended.
class TextTrace : public Observer {
public:
    /// With echo_exogenous, the prompt and each exogenous program are
    /// printed too (for sources that do not show them themselves).
    TextTrace(std::ostream& out, bool echo_exogenous) : out_(out), echo_(echo_exogenous) {}
    void on_step(const Step& step) override;
    void on_exogenous(const Step& step, const ExogenousReport& report) override;
    void on_end(const Outcome& outcome) override;

private:
    std::ostream& out_;
    bool echo_;
};

/// One JSON object per line, flushed as it happens (docs/design.md, "The run
/// contract"): start, step, exogenous, recovery and end events.
class JsonlTrace : public Observer {
public:
    /// `domain_name` is what the start event reports as the domain, and
    /// `source` what it reports as the exogenous source.
    JsonlTrace(std::ostream& out, std::string domain_name, std::string source = "")
        : out_(out), domain_name_(std::move(domain_name)), source_(std::move(source)) {}
    void on_start(const Monitor& monitor) override;
    void on_step(const Step& step) override;
    void on_exogenous(const Step& step, const ExogenousReport& report) override;
    void on_recovery(const Step& step, const ExogenousReport& report) override;
    void on_end(const Outcome& outcome) override;

private:
    std::ostream& out_;
    std::string domain_name_;
    std::string source_;
};

}  // namespace golem
