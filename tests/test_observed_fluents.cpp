// ObservedFluents (footnote 7): sensed fluent values become fictitious
// exogenous actions that make the robot's model match the world.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {
std::vector<std::string> sorted(std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
}
}  // namespace

TEST_CASE("sensed values that differ from the model become sensed actions", "[observed]") {
    const auto blocks = golem_test::blocks();
    golem::Monitor probe(golem::Program::parse(blocks, "nil"));
    const golem::Situation s0 = probe.situation();
    golem::ObservedFluents sensor({"on/2"});
    // In the world, someone put r1 on o2 and a1 on i1.
    sensor.report({"on(r1,o2)", "on(a1,i1)"});
    const golem::Program explained = sensor.next(blocks, s0, 1);
    CHECK_TERM(blocks, explained.to_string(), "sensed(on(a1,i1),true) : sensed(on(r1,o2),true)");
    // nothing new reported: nothing happened
    CHECK(sensor.next(blocks, s0, 2).is_no_op());
}

TEST_CASE("after the fictitious actions the model agrees with the sensed world", "[observed]") {
    const auto blocks = golem_test::blocks();
    // The robot builds rome; the world (sensed in full) has moved f onto e1
    // after the first step, so the model must learn of it and recover.
    std::vector<std::string> world_on{"on(f,e1)"};
    std::vector<std::string> world_clear, world_ontable;
    for (const char* b : {"r1", "r2", "o1", "o2", "o3", "m1", "m2", "a1", "i1", "i2", "s1", "n", "f"})
        world_clear.push_back(std::string("clear(") + b + ")");
    for (const char* b : {"r1", "r2", "o1", "o2", "o3", "m1", "m2", "e1", "a1", "i1", "i2", "s1", "n"})
        world_ontable.push_back(std::string("ontable(") + b + ")");
    std::vector<std::string> world = world_on;
    world.insert(world.end(), world_clear.begin(), world_clear.end());
    world.insert(world.end(), world_ontable.begin(), world_ontable.end());

    auto sensor = std::make_shared<golem::ObservedFluents>();
    sensor->report(world);
    golem::Monitor monitor(golem::Program::parse(blocks, "tower : ?(goal)"));
    monitor.set_exogenous_source(sensor);
    const golem::StepResult first = monitor.step();
    REQUIRE(first.exogenous);
    CHECK(first.exogenous->outcome == golem::ExogenousOutcome::Recovered);
    const golem::Situation& after = first.exogenous->next_situation;
    CHECK(sorted(after.fluent_atoms("on", 2)) == sorted(world_on));
    CHECK(sorted(after.fluent_atoms("clear", 1)) == sorted(world_clear));
    CHECK(sorted(after.fluent_atoms("ontable", 1)) == sorted(world_ontable));
    // f is taken off e1 again, and the run completes
    CHECK_TERM(blocks, first.exogenous->plan.at(0).to_string(), "moveToTable(f)");
    CHECK(monitor.run().status == golem::Status::Completed);
}

TEST_CASE("a sensor function is asked at every monitor call", "[observed]") {
    const auto toy = golem_test::toy();
    std::size_t asked = 0;
    auto sensor = std::make_shared<golem::ObservedFluents>(std::vector<std::string>{"has/1"}, [&] {
        ++asked;
        return std::vector<std::string>{"has(x1)"};  // the world keeps only x1, whatever the robot puts down
    });
    golem::Monitor monitor(golem::Program::parse(toy, "put(x2) : put(x3)"));
    monitor.set_exogenous_source(sensor);
    const golem::StepResult first = monitor.step();
    CHECK_TERM(toy, first.exogenous->program.to_string(), "sensed(has(x2),false) : sensed(has(x1),true)");
    CHECK(first.exogenous->outcome == golem::ExogenousOutcome::Irrelevant);
    monitor.run();
    CHECK(asked == monitor.steps());
}

TEST_CASE("a reading that is not a fluent atom is an ExogenousError", "[observed][errors]") {
    const auto blocks = golem_test::blocks();
    golem::Monitor probe(golem::Program::parse(blocks, "nil"));
    golem::ObservedFluents sensor;
    sensor.report({"on(r1,"});
    CHECK_THROWS_AS(sensor.next(blocks, probe.situation(), 1), golem::ExogenousError);
    sensor.report({"block(r1)"});
    CHECK_THROWS_AS(sensor.next(blocks, probe.situation(), 1), golem::ExogenousError);
    sensor.report({"on(X,r1)"});
    CHECK_THROWS_AS(sensor.next(blocks, probe.situation(), 1), golem::ExogenousError);
    CHECK_THROWS_AS(golem::ObservedFluents({"on"}), golem::UsageError);
    CHECK_THROWS_AS(golem::ObservedFluents({"on/two"}), golem::UsageError);
}

TEST_CASE("domains may not name an action sensed/2", "[observed][errors]") {
    CHECK_THROWS_AS(golem::Domain::load(golem_test::source_path("tests/domains/bad/sensed_action.pl")),
                    golem::LoadError);
}
