// Example 1: the paper's Section 5.2 run through the C++ API.
//
// Load the blocks world, read the monitored program `tower : ?(goal)`,
// give the monitor the paper's three disturbances (one exogenous program
// per monitor call, from a file), and print the trace as the paper does.
//
//   golem-example-01_paper_trace [DOMAIN.pl EXO-FILE]
#include <golem/golem.hpp>

#include <iostream>
#include <memory>
#include <string>

int main(int argc, char** argv) {
    const std::string source = GOLEM_SOURCE_DIR;
    const std::string domain_file = argc > 2 ? argv[1] : source + "/domains/blocks/blocks.pl";
    const std::string exo_file = argc > 2 ? argv[2] : source + "/domains/blocks/paper-5.2.exo";
    try {
        const golem::Domain blocks = golem::Domain::load(domain_file);
        golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));

        // The disturbances, checked against the domain before the run.
        monitor.set_exogenous_source(
            std::make_shared<golem::ScriptedExogenous>(golem::ScriptedExogenous::from_file(blocks, exo_file)));
        // Print what the paper prints (echoing each exogenous program).
        monitor.add_observer(std::make_shared<golem::TextTrace>(std::cout, true));

        const golem::Outcome outcome = monitor.run();
        return outcome.status == golem::Status::Completed ? 0 : 1;
    } catch (const golem::Error& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    }
}
