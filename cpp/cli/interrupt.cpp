#include "interrupt.hpp"

#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <thread>

#include "golem/error.hpp"
#include "options.hpp"

namespace golem_cli {

namespace {

/// What the watcher thread acts on; process-wide, as signals are.
struct Watch {
    std::mutex mutex;                 // guards monitor
    golem::Monitor* monitor = nullptr;  // the run a signal stops, if any
    std::atomic<bool> signalled{false};
    bool stopped_a_run = false;       // a signal stopped a run: the process is ending with status 130
    int wake[2] = {-1, -1};           // written once a signal arrived (for InterruptibleStdin)
};

Watch& watch() {
    static Watch w;
    return w;
}

const char* signal_name(int signal) { return signal == SIGTERM ? "SIGTERM" : "SIGINT"; }

void watch_signals(sigset_t signals) {
    Watch& w = watch();
    for (;;) {
        int signal = 0;
        if (sigwait(&signals, &signal) != 0) continue;
        std::lock_guard<std::mutex> lock(w.mutex);
        const bool first = !w.signalled.load();
        if (w.monitor != nullptr) {
            // the reason first: the prompt, woken next, ends the run with it
            if (first) w.monitor->request_stop(std::string("interrupted by ") + signal_name(signal));
            w.signalled.store(true);
            w.stopped_a_run = true;
            if (first && w.wake[1] >= 0) {
                const char byte = 1;
                [[maybe_unused]] const auto written = ::write(w.wake[1], &byte, 1);
            }
            continue;  // the run ends and writes its trace; further signals are the same request
        }
        // A signal that comes after one stopped the run (many signals in a
        // row) is the same request: the process is finishing that run's
        // trace and ends with status 130 anyway.
        if (w.stopped_a_run) continue;
        w.signalled.store(true);
        // Nothing to finish: loading a domain or reading input.
        const std::string message = std::string("golem: interrupted by ") + signal_name(signal) + '\n';
        [[maybe_unused]] const auto written = ::write(STDERR_FILENO, message.data(), message.size());
        ::_exit(kInterrupted);
    }
}

}  // namespace

void SignalWatcher::start() {
    ::signal(SIGPIPE, SIG_IGN);
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);
    if (::pipe(watch().wake) != 0) watch().wake[0] = watch().wake[1] = -1;
    std::thread(watch_signals, signals).detach();  // blocked in sigwait() until the process ends
}

StopOnSignal::StopOnSignal(golem::Monitor& monitor) {
    std::lock_guard<std::mutex> lock(watch().mutex);
    watch().monitor = &monitor;
    // a signal that came before the run began still stops it
    if (watch().signalled.load()) monitor.request_stop("interrupted by a signal");
}

StopOnSignal::~StopOnSignal() {
    std::lock_guard<std::mutex> lock(watch().mutex);
    watch().monitor = nullptr;
}

bool StopOnSignal::signalled() const noexcept {
    // Under the watcher's lock: a run that a signal stopped may end before
    // the watcher, which stops it first, has noted the signal.
    std::lock_guard<std::mutex> lock(watch().mutex);
    return watch().signalled.load();
}

InterruptibleStdin::int_type InterruptibleStdin::underflow() {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    for (;;) {
        pollfd fds[2] = {{STDIN_FILENO, POLLIN, 0}, {watch().wake[0], POLLIN, 0}};
        if (watch().signalled.load()) throw golem::Interrupted("interrupted by a signal while waiting for input");
        if (::poll(fds, watch().wake[0] >= 0 ? 2 : 1, -1) < 0) {
            if (errno == EINTR) continue;
            return traits_type::eof();
        }
        if ((fds[1].revents & POLLIN) != 0) continue;  // the check above throws
        const ssize_t n = ::read(STDIN_FILENO, buffer_, sizeof buffer_);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return traits_type::eof();
        setg(buffer_, buffer_, buffer_ + n);
        return traits_type::to_int_type(*gptr());
    }
}

}  // namespace golem_cli
