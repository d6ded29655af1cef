// Example 2: disturbances reported by a sensor thread, with a handshake.
//
// The main thread steps the monitor in its own control loop; a sensor
// thread, running on its own, pushes what it sees happen into a
// QueueExogenous.  With a handshake, the monitor call after step n waits
// until the sensor says it has reported everything up to the end of step
// n (step_reported), so reports never race with the monitor: the sensor
// learns which step the monitor waits for from wait_for_request().
//
//   golem-example-02_sensor_thread
#include <golem/golem.hpp>

#include <iostream>
#include <memory>
#include <string>
#include <thread>

int main() {
    try {
        const golem::Domain blocks = golem::Domain::load(std::string(GOLEM_SOURCE_DIR) + "/domains/blocks/blocks.pl");
        auto queue = std::make_shared<golem::QueueExogenous>(golem::QueueExogenous::Handshake{5.0});
        golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
        monitor.set_exogenous_source(queue);

        // The sensor thread: during the first step someone stacks f on e1
        // (the base of "rome"); during the third, n on o1.  A report it
        // cannot read is refused with the reason.
        std::thread sensor([&] {
            while (const auto step = queue->wait_for_request(5.0)) {
                if (*step == 1) queue->push(blocks, "move(f,e1)");
                if (*step == 3) {
                    queue->push(blocks, "move(n,o1)");
                    try {
                        queue->push(blocks, "move(n,");
                    } catch (const golem::ExogenousError& e) {
                        std::cout << "sensor: refused a garbled report: " << e.what() << '\n';
                    }
                }
                queue->step_reported(*step);
            }
        });

        // The control loop: one TransEM step at a time.
        golem::StepResult result;
        for (;;) {
            result = monitor.step();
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
        queue->close();  // releases the sensor
        sensor.join();

        std::cout << "ended: " << golem::to_string(result.status) << " in " << monitor.steps() << " steps\n"
                  << "final situation: " << monitor.situation().to_string() << '\n';
        return result.status == golem::Status::Completed ? 0 : 1;
    } catch (const golem::Error& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    }
}
