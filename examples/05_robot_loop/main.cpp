// Example 5: a robot's control loop.  Typed handlers per action, actions
// that take time and sometimes fail, and a sensor thread with a
// handshake.
//
// A simulated office (the real world, in C++) where the door from the
// hall to o4 is locked, which the robot's model does not know.  The
// handlers run each action on a worker thread and report how it ended;
// a failed action is a disturbance: the monitor continues from where the
// world really is and plans around it (or, for a transient failure,
// tries again).  The sensor thread reports, at the monitor's request,
// what it saw happen during each step.
//
//   golem-example-05_robot_loop
#include <golem/golem.hpp>

#include <chrono>
#include <iostream>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

/// The real office: where the robot is, and which doors are locked.
class Office {
public:
    /// Moves the robot to `room` if a door from where it is is unlocked;
    /// otherwise says why not.
    std::string go(const std::string& room) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (locked_.count({robot_, room}) || locked_.count({room, robot_}))
            return "the door from " + robot_ + " to " + room + " is locked";
        if (room == "o3" && !someone_was_in_the_way_) {
            someone_was_in_the_way_ = true;
            return "someone was in the way";
        }
        robot_ = room;
        return "";
    }
    void lock(const std::string& a, const std::string& b) {
        std::lock_guard<std::mutex> lock(mutex_);
        locked_.insert({a, b});
    }

private:
    std::mutex mutex_;
    std::string robot_ = "hall";
    std::set<std::pair<std::string, std::string>> locked_{{"hall", "o4"}};
    bool someone_was_in_the_way_ = false;
};

/// Prints the run as it happens.
struct Printer : golem::Observer {
    void on_step(const golem::Step& step) override {
        if (step.action) std::cout << "step " << step.number << ": " << step.action->to_string() << '\n';
    }
    void on_action_failed(const golem::Step&, const golem::ActionFailure& failure) override {
        std::cout << "  failed: " << failure.message << '\n';
    }
    void on_exogenous(const golem::Step&, const golem::ExogenousReport& report) override {
        if (!report.program.is_no_op()) std::cout << "  world: " << report.program.paper_text() << '\n';
        if (report.outcome == golem::ExogenousOutcome::Irrelevant) std::cout << "  (no recovery necessary)\n";
    }
    void on_recovery(const golem::Step&, const golem::ExogenousReport& report) override {
        std::cout << "  recovery:";
        for (const auto& action : report.plan) std::cout << ' ' << action.to_string();
        std::cout << '\n';
    }
};

}  // namespace

int main() {
    try {
        const golem::Domain domain =
            golem::Domain::load(std::string(GOLEM_SOURCE_DIR) + "/examples/05_robot_loop/office.pl");
        Office office;
        golem::Monitor monitor(golem::Program::parse(domain, "round"));
        monitor.add_observer(std::make_shared<Printer>());
        auto queue = std::make_shared<golem::QueueExogenous>(golem::QueueExogenous::Handshake{5.0});
        monitor.set_exogenous_source(queue);

        // Each action runs on a worker thread and reports when it ends.
        std::vector<std::thread> workers;
        monitor.on_action(
            "go", 1,
            [&](const golem::ActionCall& call, std::shared_ptr<golem::ActionRun> run) {
                const std::string room = call.args.at(0).name();
                workers.emplace_back([&office, &domain, run, room] {
                    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // driving
                    const std::string why = office.go(room);
                    if (why.empty())
                        run->succeed();
                    else if (why.find("locked") != std::string::npos)  // the robot saw which door
                        run->fail(why, golem::Program::parse_exogenous(domain, "lock(hall, " + room + ")"));
                    else
                        run->fail(why);  // transient: nothing changed
                });
            },
            golem::ActionOptions{10.0});
        monitor.on_action("give_mail", 1, [](const golem::ActionCall&, std::shared_ptr<golem::ActionRun> run) {
            run->succeed();  // quick: done before the handler returns
        });

        // The sensor: during step 5 someone locks the door from the hall to o3.
        std::thread sensor([&] {
            while (const auto step = queue->wait_for_request(5.0)) {
                if (*step == 5) {
                    office.lock("hall", "o3");
                    queue->push(domain, "lock(hall, o3)");
                }
                queue->step_reported(*step);
            }
        });

        const golem::Outcome outcome = monitor.run();
        queue->close();
        sensor.join();
        for (auto& worker : workers) worker.join();
        std::cout << "ended: " << golem::to_string(outcome.status) << " in " << outcome.steps << " steps\n"
                  << "final situation: " << outcome.situation.to_string() << '\n';
        return outcome.status == golem::Status::Completed ? 0 : 1;
    } catch (const golem::Error& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    }
}
