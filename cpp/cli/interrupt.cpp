#include "interrupt.hpp"

#include <pthread.h>

#include <ctime>

namespace golem_cli {

StopOnSignal::StopOnSignal(golem::Monitor& monitor) {
    sigemptyset(&signals_);
    sigaddset(&signals_, SIGINT);
    sigaddset(&signals_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals_, &previous_);
    watcher_ = std::thread([this, &monitor] {
        const timespec tick{0, 100 * 1000 * 1000};  // look at done_ ten times a second
        while (!done_.load()) {
            if (sigtimedwait(&signals_, nullptr, &tick) > 0) {
                signalled_.store(true);
                monitor.request_stop("interrupted by a signal (SIGINT or SIGTERM)");
            }
        }
    });
}

StopOnSignal::~StopOnSignal() {
    done_.store(true);
    watcher_.join();
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

}  // namespace golem_cli
