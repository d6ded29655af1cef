// Reproduces the Section 5.2 trace with an installed golem, and checks
// the paper's two recoveries; exit status 0 when they came out.
//   paper_trace_app blocks.pl paper-5.2.exo
#include <golem/golem.hpp>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace {
struct Plans : golem::Observer {
    std::vector<std::string> plans;
    void on_recovery(const golem::Step&, const golem::ExogenousReport& r) override {
        std::string plan;
        for (const auto& a : r.plan) plan += (plan.empty() ? "" : " ") + a.to_string();
        plans.push_back(plan);
    }
};
}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: paper_trace_app DOMAIN EXO\n";
        return 2;
    }
    try {
        const golem::Domain blocks = golem::Domain::load(argv[1]);
        golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
        monitor.set_exogenous_source(
            std::make_shared<golem::ScriptedExogenous>(golem::ScriptedExogenous::from_file(blocks, argv[2])));
        monitor.add_observer(std::make_shared<golem::TextTrace>(std::cout, true));
        auto plans = std::make_shared<Plans>();
        monitor.add_observer(plans);
        const golem::Outcome outcome = monitor.run();
        const std::vector<std::string> paper{"moveToTable(r2)", "moveToTable(r2) moveToTable(r1) moveToTable(a1)"};
        const bool same = outcome.status == golem::Status::Completed && plans->plans == paper &&
                          outcome.situation.holds("on(r1,o2) & on(o2,m2) & on(m2,e1) & ontable(e1)");
        std::cout << (same ? "paper trace reproduced\n" : "paper trace NOT reproduced\n");
        return same ? 0 : 1;
    } catch (const golem::Error& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    }
}
