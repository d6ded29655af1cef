// Example 3: a simulated world that the robot senses instead of being
// told what happened.
//
// A small C++ blocks-world simulator is the real world.  The robot's
// actions are performed in it by an ActionExecutor; between steps a
// seeded adversary moves blocks in it; and ObservedFluents senses it
// (footnote 7 of the paper): the monitor compares the sensed on/ontable/
// clear atoms with its model and explains each difference by fictitious
// sensed(Atom, Value) actions.  The monitor still builds "rome", and the
// example prints the final world as towers.
//
//   golem-example-03_simulated_world [SEED]
#include <golem/golem.hpp>

#include <cstdint>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

/// The real world: which block each block stands on ("table" for none).
class BlocksWorld {
public:
    explicit BlocksWorld(const std::vector<std::string>& blocks) {
        for (const auto& b : blocks) below_[b] = "table";
    }

    bool clear(const std::string& block) const {
        for (const auto& [b, under] : below_)
            if (under == block) return false;
        return true;
    }

    /// Performs "move(x,y)" or "moveToTable(x)"; false when not possible.
    bool perform(const std::string& action) {
        const auto open = action.find('(');
        const auto comma = action.find(',');
        const std::string name = action.substr(0, open);
        if (name == "moveToTable") {
            const std::string x = action.substr(open + 1, action.size() - open - 2);
            if (!clear(x) || below_.at(x) == "table") return false;
            below_[x] = "table";
            return true;
        }
        const std::string x = action.substr(open + 1, comma - open - 1);
        const std::string y = action.substr(comma + 1, action.size() - comma - 2);
        if (x == y || !clear(x) || !clear(y)) return false;
        below_[x] = y;
        return true;
    }

    /// The malicious agent: one random possible move.
    void disturb(std::mt19937_64& random, std::ostream& log) {
        std::vector<std::string> possible;
        for (const auto& [x, under] : below_) {
            if (!clear(x)) continue;
            if (under != "table") possible.push_back("moveToTable(" + x + ")");
            for (const auto& [y, ignored] : below_)
                if (y != x && clear(y)) possible.push_back("move(" + x + "," + y + ")");
        }
        const std::string chosen = possible[random() % possible.size()];
        perform(chosen);
        log << "  (the world: " << chosen << ")\n";
    }

    /// What the robot's sensors report: every true on/ontable/clear atom.
    std::vector<std::string> sensed() const {
        std::vector<std::string> atoms;
        for (const auto& [b, under] : below_) {
            atoms.push_back(under == "table" ? "ontable(" + b + ")" : "on(" + b + "," + under + ")");
            if (clear(b)) atoms.push_back("clear(" + b + ")");
        }
        return atoms;
    }

    void print_towers(std::ostream& out) const {
        for (const auto& [bottom, under] : below_) {
            if (under != "table") continue;
            std::string tower = bottom;
            for (std::string top = bottom;;) {
                std::string above;
                for (const auto& [b, u] : below_)
                    if (u == top) above = b;
                if (above.empty()) break;
                tower += " " + above;
                top = above;
            }
            out << "  " << tower << '\n';
        }
    }

private:
    std::map<std::string, std::string> below_;
};

/// Performs the robot's actions in the simulated world.
class SimulatorExecutor : public golem::ActionExecutor {
public:
    explicit SimulatorExecutor(BlocksWorld& world) : world_(world) {}
    golem::ExecutionResult execute(const golem::Term& action, const golem::Situation&,
                                   const golem::Situation&) override {
        const std::string text = action.to_string();
        std::cout << "robot: " << text << '\n';
        if (!world_.perform(text)) return {false, "not possible in the real world"};
        return {};
    }

private:
    BlocksWorld& world_;
};

}  // namespace

int main(int argc, char** argv) {
    const std::uint64_t seed = argc > 1 ? std::stoull(argv[1]) : 2;
    try {
        const golem::Domain blocks = golem::Domain::load(std::string(GOLEM_SOURCE_DIR) + "/domains/blocks/blocks.pl");
        BlocksWorld world({"r1", "r2", "o1", "o2", "o3", "m1", "m2", "e1", "a1", "i1", "i2", "s1", "n", "f"});
        std::mt19937_64 random(seed);

        golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
        monitor.set_executor(std::make_shared<SimulatorExecutor>(world));
        // Before each sensing, the world may move on (one time in three).
        monitor.set_exogenous_source(std::make_shared<golem::ObservedFluents>(
            std::vector<std::string>{}, [&] {
                if (random() % 3 == 0) world.disturb(random, std::cout);
                return world.sensed();
            }));

        struct Report : golem::Observer {
            void on_exogenous(const golem::Step&, const golem::ExogenousReport& r) override {
                if (r.outcome == golem::ExogenousOutcome::None) return;
                std::cout << "  sensed: " << r.program.paper_text() << " (" << golem::to_string(r.outcome) << ")\n";
                for (const auto& a : r.plan) std::cout << "  recovery: " << a.to_string() << '\n';
            }
        };
        monitor.add_observer(std::make_shared<Report>());

        const golem::Outcome outcome = monitor.run();
        std::cout << "ended: " << golem::to_string(outcome.status) << " after " << outcome.steps
                  << " steps\nthe real world, bottom to top:\n";
        world.print_towers(std::cout);
        return outcome.status == golem::Status::Completed ? 0 : 1;
    } catch (const golem::Error& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    }
}
