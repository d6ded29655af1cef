// SIGINT and SIGTERM in the golem CLI, from the first line of main to
// the last (docs/design.md, "Exit statuses").
#pragma once

#include <streambuf>

#include "golem/monitor.hpp"

namespace golem_cli {

/// Takes SIGINT and SIGTERM for the whole process.  start() blocks them
/// (in the calling thread, and so in every thread started after it) and
/// starts a thread that waits for them with sigwait(): no polling, and
/// nothing runs in a signal handler.  A signal while a monitor runs
/// (StopOnSignal) stops it, so that the trace is finished; a signal at
/// any other time (loading, reading input) ends the process at once with
/// exit status 130 and a message.  SIGPIPE is ignored, so that a trace
/// that cannot be written is a write error, not a silent death.
class SignalWatcher {
public:
    static void start();
};

/// While alive, SIGINT and SIGTERM stop `monitor` (the step in progress
/// is interrupted) instead of ending the process.  Repeated signals are
/// one request: the run ends once, with its trace.
class StopOnSignal {
public:
    explicit StopOnSignal(golem::Monitor& monitor);
    ~StopOnSignal();
    StopOnSignal(const StopOnSignal&) = delete;
    StopOnSignal& operator=(const StopOnSignal&) = delete;
    /// Whether a signal stopped the run.
    bool signalled() const noexcept;
};

/// Standard input for the interactive prompt, which a signal interrupts:
/// waiting for a line, it throws golem::Interrupted once a signal has
/// arrived (a blocked read() would not return).
class InterruptibleStdin : public std::streambuf {
protected:
    int_type underflow() override;

private:
    char buffer_[4096];
};

}  // namespace golem_cli
