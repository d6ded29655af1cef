// Example 4: a domain of your own.
//
// coffee.pl, next to this file, is a tiny domain written like the paper's
// blocks world: a robot brings coffee to the offices that ordered one.
// The world spills the coffee the robot carries (a disturbance that
// matters: the monitor plans `pick_up` again), and bob orders a coffee
// too (one that does not: the program's loop serves him as well).
//
//   golem-example-04_your_domain [coffee.pl]
#include <golem/golem.hpp>

#include <iostream>
#include <memory>
#include <string>

int main(int argc, char** argv) {
    const std::string file = argc > 1 ? argv[1] : std::string(GOLEM_SOURCE_DIR) + "/examples/04_your_domain/coffee.pl";
    try {
        const golem::Domain coffee = golem::Domain::load(file);
        const golem::Program program = *coffee.default_program();  // deliver_all : ?(done)

        // After the first step bob orders; after the second the coffee is spilled.
        std::vector<golem::Program> world{golem::Program::parse_exogenous(coffee, "order(bob)"),
                                          golem::Program::parse_exogenous(coffee, "spill")};
        golem::Monitor monitor(program);
        monitor.set_exogenous_source(std::make_shared<golem::ScriptedExogenous>(world));
        monitor.add_observer(std::make_shared<golem::TextTrace>(std::cout, true));

        const golem::Outcome outcome = monitor.run();
        std::cout << "served: ";
        for (const auto& atom : outcome.situation.fluent_atoms("served", 1)) std::cout << atom << ' ';
        std::cout << '\n';
        return outcome.status == golem::Status::Completed ? 0 : 1;
    } catch (const golem::Error& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    }
}
