// golem verify (Section 6 of the paper): against a brute-force
// enumeration of every run written apart from it
// (tests/support/verify_brute_force.pl) on small random instances of three
// domains; the answers of known setups; the counterexamples replaying with
// golem run --exo; and the command line.
#include <catch2/catch.hpp>

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

const std::string kBlocks = golem_test::source_path("domains/blocks/blocks.pl");
const std::string kFragile = golem_test::source_path("tests/domains/verify/fragile.pl");

std::string work_path(const std::string& name) { return std::string(GOLEM_TEST_WORK_DIR) + "/" + name; }

/// What a small random instance is made of.
struct Vocabulary {
    std::vector<std::string> actions;
    std::vector<std::string> conditions;
    std::vector<std::string> binders;  ///< pi programs that pick an object
    std::vector<std::string> easy;     ///< conditions that often hold, and disturbances can undo
};

const Vocabulary kThreeBlocks{
    {"move(a,b)", "move(b,c)", "move(a,c)", "move(c,a)", "moveToTable(a)", "moveToTable(b)", "moveToTable(c)"},
    {"on(a,b)", "on(b,c)", "ontable(a)", "clear(b)", "tower", "neg(on(a,c))", "on(a,b) & ontable(c)",
     "some(x, on(x,c))"},
    {"pi(x, ?(clear(x) & neg(ontable(x))) : moveToTable(x))", "pi(x, ?(clear(x)) : move(x,c))",
     "unstack"},  // a loop whose every execution ends: each round puts a block on the table
    {"ontable(c)", "clear(a)", "neg(on(c,a))", "ontable(b)", "clear(c) & ontable(b)"}};

const Vocabulary kFragileWorld{{"pickup", "putdown", "go(r1)", "go(r2)", "go(r3)"},
                               {"holding", "delivered", "robot_in(r2)", "neg(broken)", "vase_in(r3) v delivered"},
                               {"pi(r, ?(room(r) & neg(robot_in(r))) : go(r))"},
                               {"neg(broken)", "neg(holding)", "robot_in(r1) v robot_in(r2)"}};

// Objects in a list, situation patterns in clause heads, and a fluent
// computed by walking the whole history: configurations are identified
// by history there.
const Vocabulary kStyles{{"push(p)", "push(q)", "push(r)", "rest"},
                         {"pushed(p)", "neg(pushed(q))", "count_pushes(2)", "pushed(p) & pushed(r)"},
                         {"pi(x, ?(obj(x) & neg(pushed(x))) : push(x))"},
                         {"neg(pushed(q))", "neg(pushed(r))", "neg(pushed(p) & pushed(q))"}};

template <typename T>
const T& pick(std::mt19937_64& rng, const std::vector<T>& from) {
    return from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(rng)];
}

/// A random loop-free program of at most `depth` levels.
std::string random_program(std::mt19937_64& rng, const Vocabulary& v, int depth) {
    const int kind = depth <= 0 ? 0 : std::uniform_int_distribution<int>(0, 6)(rng);
    switch (kind) {
        case 0:
        case 1: return pick(rng, v.actions);
        case 2: return "?(" + pick(rng, v.conditions) + ")";
        case 3: return "(" + random_program(rng, v, depth - 1) + " : " + random_program(rng, v, depth - 1) + ")";
        case 4: return "(" + random_program(rng, v, depth - 1) + " | " + random_program(rng, v, depth - 1) + ")";
        case 5: return pick(rng, v.binders);
        default:
            return "if(" + pick(rng, v.conditions) + ", " + random_program(rng, v, depth - 1) + ", " +
                   random_program(rng, v, depth - 1) + ")";
    }
}

/// One random verification problem: the program, P, Q and the bounds.
struct Instance {
    std::string program;
    std::string post;
    std::string pre = "true";
    std::string property;
    std::size_t disturbances = 0;
    std::size_t exo_length = 1;
    std::string mode;
    std::size_t max_recovery = 1;
    std::size_t max_steps = 6;  ///< 0: no limit (loop-free programs and at most two recoveries end)

    /// The options of verify/4, or of brute_force/4, which needs a bound
    /// (one no run of these programs reaches stands for none).
    std::string prolog_options(bool brute_force = false) const {
        std::ostringstream o;
        o << "[property(" << property << "), post(" << post << "), pre(" << pre << "), disturbances(" << disturbances
          << "), exo_length(" << exo_length << "), max_steps(" << (brute_force && max_steps == 0 ? 100 : max_steps)
          << ")]";
        return o.str();
    }
    std::string context_options(const std::string& evaluator) const {
        return "[mode(" + mode + "), max_recovery(" + std::to_string(max_recovery) + "), evaluator(" + evaluator +
               ")]";
    }
    std::string describe() const {
        return program + " | P " + post + " | Q " + pre + " | " + property + " | K " + std::to_string(disturbances) +
               " L " + std::to_string(exo_length) + " | " + mode + " | max recovery " + std::to_string(max_recovery) +
               " | max steps " + std::to_string(max_steps);
    }
};

Instance random_instance(std::uint64_t seed, const Vocabulary& v) {
    std::mt19937_64 rng(seed);
    Instance i;
    if (std::uniform_int_distribution<int>(0, 1)(rng) == 0) {
        // a short program that mostly terminates, and a goal disturbances undo
        i.post = pick(rng, v.easy);
        i.program = random_program(rng, v, 2) + " : ?(" + i.post + ")";
    } else {
        i.post = pick(rng, v.conditions);
        i.program = random_program(rng, v, 3);
        if (std::uniform_int_distribution<int>(0, 1)(rng) == 0) i.program += " : ?(" + i.post + ")";
    }
    if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) i.pre = pick(rng, v.conditions);
    static const std::vector<std::string> properties{"weak", "strong", "even_stronger", "system"};
    i.property = pick(rng, properties);
    static const std::vector<std::size_t> disturbances{0, 1, 2, 2};
    i.disturbances = pick(rng, disturbances);
    i.exo_length = i.disturbances == 2 ? 1 : std::uniform_int_distribution<std::size_t>(1, 2)(rng);
    i.mode = std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? "brave" : "cautious";
    static const std::vector<std::size_t> bounds{0, 1, 1, 2};
    i.max_recovery = pick(rng, bounds);
    static const std::vector<std::size_t> steps{0, 3, 5};
    i.max_steps = pick(rng, steps);
    return i;
}

/// The answer term of golem_verify:verify/4 for an instance, with extra
/// options (a Prolog list's elements, or empty).
std::string verify_answer(const golem::Domain& domain, const Instance& i, const std::string& extra) {
    std::string options = i.prolog_options();
    if (!extra.empty()) options = "[" + extra + ", " + options.substr(1);
    const auto found =
        golem_test::solutions(domain, "A", "verify(" + i.program + ", " + options + ", A, Ctx)", i.context_options("native"));
    REQUIRE(found.size() == 1);
    return found[0];
}

/// Brute force and golem verify agree on every seed: the same answer, a
/// counterexample with the fewest disturbances and then the fewest steps,
/// and it fails where it says when the run is followed.  Threads and
/// witness reuse change neither the answer nor the counts.
/// How many instances failed, by the disturbances of their counterexample.
struct Tally {
    std::size_t holding = 0;
    std::size_t failing[3] = {0, 0, 0};
};

void agree_on_seeds(const std::string& domain_file, const Vocabulary& v, std::uint64_t first, std::uint64_t last,
                    Tally& tally) {
    const golem::Domain domain = golem::Domain::load(golem_test::source_path(domain_file));
    for (std::uint64_t seed = first; seed <= last; ++seed) {
        const Instance i = random_instance(seed, v);
        INFO("seed " << seed << ": " << i.describe());
        const auto brute = golem_test::solutions(domain, "A", "brute_force(" + i.program + ", " + i.prolog_options(true) +
                                                                  ", A, Ctx)",
                                                 i.context_options("regression"));
        REQUIRE(brute.size() == 1);
        const std::string answer = verify_answer(domain, i, "");
        INFO("brute force: " << brute[0] << "\ngolem verify: " << answer);
        CHECK(verify_answer(domain, i, "threads(2)") == answer);
        CHECK(verify_answer(domain, i, "reuse_witnesses(false)") == answer);
        if (brute[0] == "holds") {
            CHECK(answer.rfind("holds(", 0) == 0);
            ++tally.holding;
            continue;
        }
        REQUIRE(answer.rfind("fails(", 0) == 0);
        // fails(counterexample(Exos, Step, Did, Why), Stats): compare K and Step
        const auto summary = golem_test::solutions(
            domain, "K-Step",
            "(verify(" + i.program + ", " + i.prolog_options() +
                ", fails(counterexample(Exos, Step, _, _), _), Ctx), exclude(==(noOp), Exos, D), length(D, K))",
            i.context_options("native"));
        REQUIRE(summary.size() == 1);
        ++tally.failing[std::stoul(summary[0].substr(0, summary[0].find('-')))];
        CHECK(brute[0] == "fails(" + summary[0].substr(0, summary[0].find('-')) + "," +
                              summary[0].substr(summary[0].find('-') + 1) + ")");
        const auto replayed = golem_test::solutions(
            domain, "Fails",
            "(verify(" + i.program + ", " + i.prolog_options() +
                ", fails(counterexample(Exos, _, _, _), _), Ctx), brute_force_replay(" + i.program + ", Exos, " +
                i.prolog_options(true) + ", Fails, Ctx))",
            i.context_options("native"));
        CHECK(replayed == std::vector<std::string>{"true"});
    }
}

}  // namespace

/// The instances cover both answers, and counterexamples with 0, 1 and
/// (where the domain's disturbances can make one) 2 disturbances.
void check_spread(const Tally& tally, std::size_t with_two) {
    INFO("holds " << tally.holding << ", fails with 0/1/2 disturbances " << tally.failing[0] << "/"
                  << tally.failing[1] << "/" << tally.failing[2]);
    CHECK(tally.holding >= 10);
    CHECK(tally.failing[0] >= 10);
    CHECK(tally.failing[1] >= 5);
    CHECK(tally.failing[2] >= with_two);
}

TEST_CASE("golem verify equals a brute-force enumeration on the three-blocks world: seeds 1-400",
          "[verify][differential]") {
    Tally tally;
    agree_on_seeds("tests/domains/verify/three_blocks.pl", kThreeBlocks, 1, 400, tally);
    check_spread(tally, 2);
}

TEST_CASE("golem verify equals a brute-force enumeration on the fragile vase (Knowledge in Action style): seeds 1-400",
          "[verify][differential]") {
    Tally tally;
    agree_on_seeds("tests/domains/verify/fragile.pl", kFragileWorld, 1, 400, tally);
    check_spread(tally, 0);  // a drop breaks the vase for good: one disturbance is enough
}

TEST_CASE("golem verify equals a brute-force enumeration on a history-dependent domain: seeds 1-400",
          "[verify][differential]") {
    Tally tally;
    agree_on_seeds("tests/domains/book/styles.pl", kStyles, 1, 400, tally);
    check_spread(tally, 2);
}

TEST_CASE("a run cut at its step bound is followed again where it comes back with more disturbances but fewer steps",
          "[verify]") {
    // Take the tower a-b-c down, then ?(ontable(a)): four steps (a test and
    // a move for each of a and b) and the final test, the fifth.  With at
    // most 4 steps the undisturbed run is cut before its final test.  A
    // world that takes b down itself after step 2 saves the robot two
    // steps: the configuration (the loop, every block on the table) comes
    // again after 2 steps instead of 4, so the final test is step 3, and a
    // second disturbance then undoes ontable(a) where nothing repairs it
    // any more (nil terminates).  The first such second disturbance in
    // declaration order is move(a,b).
    const golem::Domain domain = golem::Domain::load(golem_test::source_path("tests/domains/verify/three_blocks.pl"));
    golem::VerifyOptions options;
    options.disturbances = 2;
    options.max_steps = 4;
    const auto found = golem::verify(golem::Program::parse(domain, "unstack : ?(ontable(a))"), options);
    CHECK(found.verdict == golem::Verdict::Fails);
    CHECK(found.step == 3);
    CHECK(found.exogenous == std::vector<std::string>{"noOp", "moveToTable(b)", "move(a,b)"});
    // with room for the whole run the same failure comes after the final
    // test of the undisturbed run, step 5, with one disturbance
    options.max_steps = 0;
    const auto unbounded = golem::verify(golem::Program::parse(domain, "unstack : ?(ontable(a))"), options);
    CHECK(unbounded.step == 5);
    CHECK(unbounded.exogenous == std::vector<std::string>{"noOp", "noOp", "noOp", "noOp", "move(a,b)"});
}

TEST_CASE("the brave interpreter on the paper's program fails with no disturbance: it commits to makeParis",
          "[verify]") {
    golem::VerifyOptions options;
    options.monitor.mode = golem::Mode::Brave;
    options.disturbances = 0;
    for (const auto property : {golem::Property::Weak, golem::Property::Strong}) {
        options.property = property;
        const auto found = golem::verify(golem::Program::parse(golem_test::blocks(), "tower : ?(goal)"), options);
        CHECK(found.verdict == golem::Verdict::Fails);
        CHECK(found.step == 1);
        CHECK(found.exogenous == std::vector<std::string>{"noOp"});
        CHECK_THAT(found.message, Catch::Contains("with 0 disturbances: after step 1") &&
                                      Catch::Contains("no off-line execution ending where goal holds"));
    }
    // the cautious interpreter looks ahead and takes makeRome
    options.monitor.mode = golem::Mode::Cautious;
    CHECK(golem::verify(golem::Program::parse(golem_test::blocks(), "tower : ?(goal)"), options).verdict ==
          golem::Verdict::Holds);
}

TEST_CASE("the paper's program with the monitor's recovery bound 1 fails strong correctness on the Section 5.2 "
          "disturbances, and its counterexample ends unrecoverable under golem run",
          "[verify]") {
    const golem::Domain blocks = golem_test::blocks();
    golem::VerifyOptions options;
    options.exo_actions = "move(n,m1), move(f,n), move(i2,o3), move(i1,o1), move(r2,o2), move(a1,o2), move(r1,a1), "
                          "move(r2,r1)";
    options.exo_length = 3;
    options.pre = "neg(goal)";
    options.monitor.max_recovery = 1;
    const golem::Program program = golem::Program::parse(blocks, "tower : ?(goal)");
    const auto found = golem::verify(program, options);
    REQUIRE(found.verdict == golem::Verdict::Fails);
    CHECK_THAT(found.message, Catch::Contains("no recovery plan of at most 1 action repairs it"));
    // step 2 picked m1 for rome's "m"; n onto m1 and f onto n bury it under
    // two blocks, and no plan of one action frees it
    CHECK(found.exogenous == std::vector<std::string>{"noOp", "move(n,m1):move(f,n)"});

    std::vector<golem::Program> script;
    for (const auto& text : found.exogenous) script.push_back(golem::Program::parse_exogenous(blocks, text));
    golem::MonitorOptions monitor_options;
    monitor_options.max_recovery = 1;
    golem::Monitor monitor(program, monitor_options);
    monitor.set_exogenous_source(std::make_shared<golem::ScriptedExogenous>(script));
    const golem::Outcome outcome = monitor.run();
    CHECK(outcome.status == golem::Status::Unrecoverable);
    CHECK(outcome.steps == found.step);

    // the command line writes the same counterexample, and the command it
    // gives to replay it (with --max-recovery 1) ends the same way
    const std::string prefix = work_path("paper-max-recovery-1");
    const auto cli = golem_test::cli("verify " + kBlocks + " --max-recovery 1 --exo-length 3 --exo-actions '" +
                                         *options.exo_actions + "' --pre 'neg(goal)' --counterexample " + prefix,
                                     false);
    CHECK(cli.status == 1);
    std::istringstream exo_file(golem_test::file_text(prefix + ".exo"));
    std::string comment, how, command;
    std::getline(exo_file, comment);
    std::getline(exo_file, how);
    std::getline(exo_file, command);
    REQUIRE(command.rfind("% golem run ", 0) == 0);
    CHECK_THAT(command, Catch::Contains("--max-recovery 1"));
    const auto replayed = golem_test::cli(command.substr(std::string("% golem ").size()) + " --trace jsonl", false);
    CHECK(replayed.status == 1);
    CHECK_THAT(replayed.out, Catch::Contains("\"event\":\"end\",\"status\":\"unrecoverable\""));

    // with the paper's bound of 3 every such disturbance is repaired
    options.monitor.max_recovery = 3;
    CHECK(golem::verify(program, options).verdict == golem::Verdict::Holds);
}

TEST_CASE("a drop that breaks the vase for good: weak correctness holds, strong fails, and the counterexample replays "
          "with golem run --exo to an unrecoverable end",
          "[verify][cli]") {
    const auto weak = golem_test::cli("verify " + kFragile + " --property weak", false);
    CHECK(weak.status == 0);
    CHECK_THAT(weak.out, Catch::StartsWith("holds within the bounds: weak termination and correctness, P = delivered"));

    const std::string prefix = work_path("fragile-counterexample");
    const auto strong = golem_test::cli("verify " + kFragile + " --counterexample " + prefix, false);
    CHECK(strong.status == 1);
    CHECK_THAT(strong.out, Catch::StartsWith("fails: strong termination and correctness, P = delivered, with 1 "
                                             "disturbance: after step 1 the exogenous program drop happens, the "
                                             "monitor finds no recovery plan"));
    const auto run = golem_test::cli("run " + kFragile + " --exo " + prefix + ".exo --trace jsonl", false);
    CHECK(run.status == 1);
    CHECK_THAT(run.out, Catch::Contains("\"event\":\"end\",\"status\":\"unrecoverable\""));
    // the trace written beside it is that run, and golem replay agrees
    CHECK(golem_test::cli("replay " + prefix + ".jsonl", false).status == 0);
    CHECK(golem_test::cli("report " + prefix + ".jsonl -o " + prefix + ".html", false).status == 0);
}

TEST_CASE("even stronger correctness and the system property tell apart a program with a branch that misses P",
          "[verify][cli]") {
    // strong holds: the branch to r2 ends where delivered holds
    const std::string program = " --program 'pickup : (go(r2) | go(r3)) : putdown' --post delivered --disturbances 0";
    CHECK(golem_test::cli("verify " + kFragile + program, false).status == 0);
    const auto even = golem_test::cli("verify " + kFragile + program + " --property even-stronger", false);
    CHECK(even.status == 1);
    CHECK_THAT(even.out, Catch::Contains("has an off-line execution ending where delivered does not hold: "
                                         "go(r3):putdown"));
    // the cautious interpreter takes the branch to r2: every run ends well
    CHECK(golem_test::cli("verify " + kFragile + program + " --property system", false).status == 0);
    // the brave one takes the first branch, to r3 here
    const auto brave = golem_test::cli("verify " + kFragile +
                                           " --program 'pickup : (go(r3) | go(r2)) : putdown' --post delivered "
                                           "--disturbances 0 --property system --mode brave",
                                       false);
    CHECK(brave.status == 1);
    CHECK_THAT(brave.out, Catch::Contains("the run terminates after step 3 and ends where delivered does not hold"));
}

TEST_CASE("the paper's domain verifies with single moves that leave the letters' blocks alone, and with every single "
          "move before the goal is reached",
          "[verify][cli]") {
    const auto alone = golem_test::cli(
        "verify " + kBlocks + " --exo-actions 'move(n,f), move(f,n), moveToTable(n), moveToTable(f)' --json", false);
    CHECK(alone.status == 0);
    CHECK_THAT(alone.out, Catch::Contains("\"verdict\":\"holds\""));
    // every single move, checked where the goal does not hold yet
    const auto before = golem_test::cli("verify " + kBlocks + " --pre 'neg(goal)' --json", false);
    CHECK(before.status == 0);
    // and after the last step a disturbance undoes the goal, which nothing
    // repairs any more: the program left is nil, which terminates
    const auto after = golem_test::cli("verify " + kBlocks, false);
    CHECK(after.status == 1);
    CHECK_THAT(after.out, Catch::Contains("after step 8 the exogenous program moveToTable(r1) happens, the monitor "
                                          "finds it irrelevant and keeps the program"));
}

TEST_CASE("a long verification tells how far it has got, and golem verify shows it on a terminal",
          "[verify][progress]") {
    golem::VerifyOptions options;
    options.pre = "neg(goal)";
    options.disturbances = 2;  // about a minute here: stopped at 2.5 s
    options.seconds = 2.5;
    std::vector<golem::SearchProgress> seen;
    options.on_progress = [&seen](const golem::SearchProgress& p) {
        if (p.search == golem::SearchProgress::Search::Verify) seen.push_back(p);
    };
    const auto found = golem::verify(golem::Program::parse(golem_test::blocks(), "tower : ?(goal)"), options);
    CHECK(found.verdict == golem::Verdict::Unknown);
    CHECK(found.budget == "seconds");
    REQUIRE_FALSE(seen.empty());
    std::size_t tested = 0;
    for (const auto& p : seen) {
        CHECK(p.seconds >= 1.0);  // nothing is said of a search in its first second
        CHECK(p.tested > tested);
        CHECK(p.depth <= found.counts.depth);
        tested = p.tested;
    }
    // a tick for each configuration and each monitor call examined (noOp
    // too, at most one per configuration), not for each world the monitor
    // tests; reports come at most once a second, so the last one says less
    // than the end does
    CHECK(tested <= 2 * found.counts.configurations + found.counts.disturbances);

    // script(1) gives the command a terminal; its output is what the terminal showed
    const auto r = golem_test::run_command("script -qec \"" + std::string(GOLEM_CLI) + " verify " + kBlocks +
                                           " --pre 'neg(goal)' --disturbances 2 --seconds 2.5\" /dev/null");
    CHECK(r.status == 3);
    CHECK_THAT(r.out, Catch::Contains("\rverifying: ") &&
                          Catch::Contains(" configurations and monitor calls, runs of up to "));
    CHECK_THAT(r.out, Catch::Contains("\r\033[Kunknown: strong termination and correctness was not settled"));
    // and nothing of it where stderr is not a terminal
    const auto plain = golem_test::cli("verify " + kBlocks + " --pre 'neg(goal)' --disturbances 2 --seconds 1.5", true);
    CHECK(plain.status == 3);
    CHECK_THAT(plain.out, !Catch::Contains("verifying:"));
}

TEST_CASE("golem verify: threads give the same answer and counts, a budget gives unknown, bad input is refused",
          "[verify][cli]") {
    const std::string base = "verify " + kBlocks + " --pre 'neg(goal)' --json";
    const auto one = golem_test::cli(base + " --threads 1", false);
    const auto two = golem_test::cli(base + " --threads 2", false);
    CHECK(one.status == 0);
    CHECK(one.out == two.out);
    // and where it fails, having examined part of a batch of a few hundred
    // monitor calls: the same counts too
    const auto fails_one = golem_test::cli("verify " + kBlocks + " --json --threads 1", false);
    const auto fails_two = golem_test::cli("verify " + kBlocks + " --json --threads 2", false);
    CHECK(fails_one.status == 1);
    CHECK(fails_one.out == fails_two.out);

    const auto unknown = golem_test::cli("verify " + kBlocks + " --max-configurations 5", false);
    CHECK(unknown.status == 3);
    CHECK_THAT(unknown.out, Catch::StartsWith("unknown: strong termination and correctness was not settled: the "
                                              "search stopped at its budget of 5 configurations"));

    const auto post = golem_test::cli("verify " + kBlocks + " --post 'nowhere(x)'", true);
    CHECK(post.status == 2);
    CHECK_THAT(post.out, Catch::Contains("the postcondition P: unknown condition nowhere(x)"));
    const auto actions = golem_test::cli("verify " + kBlocks + " --exo-actions 'fly(x)'", true);
    CHECK(actions.status == 2);
    CHECK_THAT(actions.out, Catch::Contains("fly(x) is not an exogenous action of the domain"));
    const auto no_test = golem_test::cli("verify " + kBlocks + " --program tower", true);
    CHECK(no_test.status == 2);
    CHECK_THAT(no_test.out, Catch::Contains("the program does not end in a test"));
    CHECK(golem_test::cli("verify " + kBlocks + " --property strongest", false).status == 2);
    CHECK(golem_test::cli("verify " + kBlocks + " --threads 0", false).status == 2);
}
