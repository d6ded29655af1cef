// Turns SIGINT (and SIGTERM) into Monitor::request_stop() for a CLI run.
#pragma once

#include <signal.h>

#include <atomic>
#include <thread>

#include "golem/monitor.hpp"

namespace golem_cli {

/// While alive, SIGINT and SIGTERM stop `monitor` (the step in progress is
/// interrupted) instead of killing the process, so the trace is finished.
/// The signals are blocked in the calling thread and taken by a thread of
/// this guard with sigtimedwait(), which calls request_stop() outside any
/// signal handler.
class StopOnSignal {
public:
    explicit StopOnSignal(golem::Monitor& monitor);
    ~StopOnSignal();
    StopOnSignal(const StopOnSignal&) = delete;
    StopOnSignal& operator=(const StopOnSignal&) = delete;
    /// Whether a signal stopped the run.
    bool signalled() const noexcept { return signalled_.load(); }

private:
    sigset_t signals_{};
    sigset_t previous_{};
    std::atomic<bool> done_{false};
    std::atomic<bool> signalled_{false};
    std::thread watcher_;
};

}  // namespace golem_cli
