#include "golem/action.hpp"

#include <condition_variable>
#include <mutex>

namespace golem {

/// The report and the cancellation, under one lock.
struct ActionRun::State {
    mutable std::mutex mutex;
    std::condition_variable changed;
    ActionStatus status = ActionStatus::Running;
    std::string message;
    std::optional<Program> instead;
    bool cancelled = false;
    std::vector<std::function<void()>> on_cancel;

    /// Records the first report; later ones are ignored.
    void report(ActionStatus reported, std::string why, std::optional<Program> what_instead) {
        {
            std::lock_guard<std::mutex> lock(mutex);
            if (status != ActionStatus::Running) return;
            status = reported;
            message = std::move(why);
            instead = std::move(what_instead);
        }
        changed.notify_all();
    }
};

ActionRun::ActionRun() : state_(std::make_unique<State>()) {}
ActionRun::~ActionRun() = default;

void ActionRun::succeed() { state_->report(ActionStatus::Succeeded, {}, std::nullopt); }
void ActionRun::fail(std::string why, std::optional<Program> instead) {
    state_->report(ActionStatus::Failed, std::move(why), std::move(instead));
}
void ActionRun::abort(std::string why) { state_->report(ActionStatus::Aborted, std::move(why), std::nullopt); }

ActionStatus ActionRun::status() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->status;
}
std::string ActionRun::message() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->message;
}
std::optional<Program> ActionRun::instead() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->instead;
}
bool ActionRun::cancelled() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->cancelled;
}

void ActionRun::on_cancel(std::function<void()> callback) {
    {
        std::lock_guard<std::mutex> lock(state_->mutex);
        if (!state_->cancelled) {
            state_->on_cancel.push_back(std::move(callback));
            return;
        }
    }
    callback();
}

void ActionRun::cancel() {
    std::vector<std::function<void()>> callbacks;
    {
        std::lock_guard<std::mutex> lock(state_->mutex);
        if (state_->cancelled) return;
        state_->cancelled = true;
        callbacks.swap(state_->on_cancel);
    }
    state_->changed.notify_all();
    for (auto& callback : callbacks) callback();  // outside the lock: a callback may report
}

ActionStatus ActionRun::wait_until(std::optional<std::chrono::steady_clock::time_point> deadline) {
    std::unique_lock<std::mutex> lock(state_->mutex);
    const auto done = [&] { return state_->status != ActionStatus::Running || state_->cancelled; };
    if (deadline)
        state_->changed.wait_until(lock, *deadline, done);
    else
        state_->changed.wait(lock, done);
    return state_->status;
}

}  // namespace golem
