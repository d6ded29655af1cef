// Example 2: disturbances reported by a sensor thread.
//
// The main thread steps the monitor in its own control loop; a sensor
// thread, running on its own, pushes what it sees happen into a
// QueueExogenous.  At each monitor call the monitor takes everything
// pushed since the last call as one exogenous program.
//
//   golem-example-02_sensor_thread
#include <golem/golem.hpp>

#include <atomic>
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

int main() {
    try {
        const golem::Domain blocks = golem::Domain::load(std::string(GOLEM_SOURCE_DIR) + "/domains/blocks/blocks.pl");
        auto queue = std::make_shared<golem::QueueExogenous>();
        golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
        monitor.set_exogenous_source(queue);

        // The sensor thread: after the first step someone stacks f on e1
        // (the base of "rome"); after the third, n on o1.  A report it
        // cannot read is refused with the reason.
        std::atomic<std::size_t> steps_done{0};
        std::atomic<int> reports{0};
        auto wait_for = [](const auto& counter, auto value) {
            while (counter.load() < value) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        };
        std::thread sensor([&] {
            wait_for(steps_done, 1u);
            queue->push(blocks, "move(f,e1)");
            reports.store(1);
            wait_for(steps_done, 3u);
            queue->push(blocks, "move(n,o1)");
            try {
                queue->push(blocks, "move(n,");
            } catch (const golem::ExogenousError& e) {
                std::cout << "sensor: refused a garbled report: " << e.what() << '\n';
            }
            reports.store(2);
        });

        // The control loop: one TransEM step at a time.  (It waits for the
        // sensor only so that the example prints the same every time.)
        golem::StepResult result;
        for (;;) {
            if (monitor.steps() == 1) wait_for(reports, 1);
            if (monitor.steps() == 3) wait_for(reports, 2);
            result = monitor.step();
            steps_done.store(monitor.steps());
            if (result.step)
                std::cout << "step " << result.step->number << ": "
                          << (result.step->action ? result.step->action->to_string() : "test") << '\n';
            if (result.exogenous && !result.exogenous->program.is_no_op()) {
                std::cout << "  world: " << result.exogenous->program.paper_text() << " ("
                          << golem::to_string(result.exogenous->outcome) << ")\n";
                for (const auto& action : result.exogenous->plan)
                    std::cout << "  recovery: " << action.to_string() << '\n';
            }
            if (result.status != golem::Status::Running) break;
        }
        sensor.join();

        std::cout << "ended: " << golem::to_string(result.status) << " in " << monitor.steps() << " steps\n"
                  << "final situation: " << monitor.situation().to_string() << '\n';
        return result.status == golem::Status::Completed ? 0 : 1;
    } catch (const golem::Error& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    }
}
