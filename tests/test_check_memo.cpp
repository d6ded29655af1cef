// The memo of failed checks (cpp/src/native/check_memo.cpp) against
// running the check, on seeded random worlds of several domains written
// in different styles (tests/support/check_memo_differential.pl): the
// same answer for every world, and many worlds answered without running
// the check, so that the comparison exercises the memo.  That fast
// recovery still returns the listing's plans is
// tests/test_recovery_differential.cpp's business.
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "golem/golem.hpp"
#include "support/prolog_test.hpp"

namespace {

struct MemoReport {
    std::string text;  ///< ok(Worlds, Answered, Failed, Unmade, Possible) or a mismatch
    long worlds = 0, answered = 0, failed = 0, unmade = 0, possible = 0;
    std::size_t remembered_atoms = 0;  ///< atoms the probe trees answered (the store's count)
};

MemoReport compare(const golem::Domain& domain, const std::string& program, int first, int count, int max_length) {
    const std::string goal = "memo_differential(" + domain.module() + ", \"" + program + "\", " +
                             std::to_string(first) + ", " + std::to_string(count) + ", " +
                             std::to_string(max_length) + ", R)";
    const std::size_t before = golem::native_store_statistics().remembered_atoms;
    const auto found = golem_test::solutions(domain, "R", goal);
    REQUIRE(found.size() == 1);
    MemoReport r;
    r.remembered_atoms = golem::native_store_statistics().remembered_atoms - before;
    r.text = found[0];
    std::sscanf(r.text.c_str(), "ok(%ld,%ld,%ld,%ld,%ld)", &r.worlds, &r.answered, &r.failed, &r.unmade,
                &r.possible);
    return r;
}

/// MemoReport from the text of one ok(...) or mismatch report.
MemoReport parse(const std::string& text) {
    MemoReport r;
    r.text = text;
    std::sscanf(r.text.c_str(), "ok(%ld,%ld,%ld,%ld,%ld)", &r.worlds, &r.answered, &r.failed, &r.unmade, &r.possible);
    return r;
}

golem::Domain load(const std::string& relative) { return golem::Domain::load(golem_test::source_path(relative)); }

}  // namespace

TEST_CASE("a remembered failed check answers as running it does, on random worlds of the blocks world",
          "[recovery][check_memo]") {
    const auto r = compare(golem_test::blocks(), "tower : ?(goal)", 1, 400, 6);
    INFO(r.text);
    CHECK(r.worlds == 400);
    CHECK(r.failed > 100);
    CHECK(r.answered > 50);
    CHECK(r.unmade > 50);
    CHECK(r.possible > 100);
    CHECK(r.remembered_atoms > 0);
    // the rest of the paper's program after its second step, from worlds
    // the first two moves may not have reached
    const auto rest = compare(golem_test::blocks(), "move(m2, e1) : pi(b2, ?(o(b2)) : move(b2, m2)) : ?(goal)", 1, 400, 6);
    INFO(rest.text);
    CHECK(rest.worlds == 400);
    CHECK(rest.answered > 50);
    CHECK(rest.unmade > 50);
    CHECK(rest.possible > 100);
    CHECK(rest.remembered_atoms > 0);
}

TEST_CASE("a remembered failed check answers as running it does on domains of other styles",
          "[recovery][check_memo]") {
    const auto computed = load("tests/domains/spellings/computed_letters.pl");
    const auto letters = compare(computed, "tower : ?(goal)", 1, 200, 6);
    INFO(letters.text);
    CHECK(letters.worlds == 200);
    CHECK(letters.answered > 20);
    CHECK(letters.unmade > 20);
    CHECK(letters.possible > 100);
    CHECK(letters.remembered_atoms > 0);

    const auto coffee = load("examples/04_your_domain/coffee.pl");
    const auto served = compare(coffee, coffee.default_program()->to_string(), 1, 200, 5);
    INFO(served.text);
    CHECK(served.worlds == 200);
    CHECK(served.answered > 20);
    CHECK(served.unmade > 20);
    CHECK(served.possible > 100);
    CHECK(served.remembered_atoms > 0);

    const auto toy = golem_test::toy();
    const auto down = compare(toy, "put_two(x1, x2) : put(x3) : ?(all_down)", 1, 200, 4);
    INFO(down.text);
    CHECK(down.worlds == 200);
    CHECK(down.answered > 20);
    CHECK(down.unmade > 20);
    CHECK(down.possible > 100);
    CHECK(down.remembered_atoms > 0);

    // Knowledge in Action style, not/1 in the axioms: terminates where
    // exactly one lamp is on
    const auto lamps = load("tests/domains/book/lamps.pl");
    const auto lit = compare(lamps, "pi(n, ?(on(n)) : down(n)) : ?(dark)", 1, 200, 4);
    INFO(lit.text);
    CHECK(lit.worlds == 200);
    CHECK(lit.failed > 20);
    CHECK(lit.answered > 20);
    CHECK(lit.unmade > 20);
    CHECK(lit.possible > 100);
    // (its checks first ask on(N) with N unbound: the probe trees, which
    // keep ground atoms, have nothing to answer here)

    // Effects the store gives without Prolog (golem_frame_axioms:
    // effect_rules/3) read the world too: same(X)'s a last_swap(Y, Y),
    // twin(X)'s two painted/2 atoms through a variable
    const auto frames = load("tests/domains/frames/frames.pl");
    const auto same = compare(frames, "touch(a) : ?(same(a))", 1, 200, 5);
    INFO(same.text);
    CHECK(same.worlds == 200);
    CHECK(same.failed > 20);
    CHECK(same.answered > 20);
    const auto twin = compare(frames, "swap(a, b) : ?(twin(a))", 1, 200, 5);
    INFO(twin.text);
    CHECK(twin.worlds == 200);
    CHECK(twin.failed > 20);
    CHECK(twin.answered > 20);

    // A domain whose axioms take situations apart reads the history: its
    // checks are never remembered (and recovery takes the listing's search)
    const auto styles = load("tests/domains/book/styles.pl");
    const auto styled = compare(styles, styles.default_program()->to_string(), 1, 200, 4);
    INFO(styled.text);
    CHECK(styled.worlds == 200);
    CHECK(styled.failed > 20);
    CHECK(styled.answered == 0);
    CHECK(styled.unmade == 0);
    CHECK(styled.possible == 0);
}

TEST_CASE("what preconditions and axioms answered for one search answers for the next search of the domain as running them does",
          "[recovery][check_memo]") {
    // Two searches sharing an action table, with two programs: the second
    // memo starts with the first one's answers (kept by rank), which must
    // still agree with running the preconditions and checks
    const auto blocks = golem_test::blocks();
    const std::string goal =
        "shared_memo_differential(" + blocks.module() +
        ", [\"tower : ?(goal)\", \"move(m2, e1) : pi(b2, ?(o(b2)) : move(b2, m2)) : ?(goal)\"], 1, 300, 6, "
        "[R1, R2], Known)";
    const auto found = golem_test::solutions(blocks, "R1-R2-Known", goal);
    REQUIRE(found.size() == 1);
    INFO(found[0]);
    long known = -1;
    const std::size_t dash = found[0].rfind('-');
    std::sscanf(found[0].c_str() + dash + 1, "%ld", &known);
    const std::size_t middle = found[0].find(")-");
    const MemoReport first = parse(found[0].substr(0, middle + 1));
    const MemoReport second = parse(found[0].substr(middle + 2, dash - middle - 2));
    CHECK(first.worlds == 300);
    CHECK(second.worlds == 300);
    // the second memo knew preconditions in s0 before it ran any ...
    CHECK(known > 10);
    // ... and answered many more than it had learnt itself
    CHECK(second.possible > first.possible);
    CHECK(second.unmade > 50);
}

TEST_CASE("answers kept between searches agree with running them on domains of other styles", "[recovery][check_memo]") {
    // the computed-letters blocks world, the coffee robot, the toy domain,
    // Knowledge in Action style with not/1, and frames.pl (do(A, S) in
    // heads, compound action arguments)
    struct Case {
        const char* file;
        std::string first, second;
        int max_length;
    };
    const std::vector<Case> cases = {
        {"tests/domains/spellings/computed_letters.pl", "tower : ?(goal)", "move(m2, e1) : ?(goal)", 6},
        {"examples/04_your_domain/coffee.pl", "", "", 5},
        {"tests/domains/toy.pl", "put_two(x1, x2) : put(x3) : ?(all_down)", "put(x3) : ?(all_down)", 4},
        {"tests/domains/book/lamps.pl", "pi(n, ?(on(n)) : down(n)) : ?(dark)", "?(dark)", 4},
        {"tests/domains/frames/frames.pl", "", "", 5},
    };
    for (const Case& c : cases) {
        const auto domain = load(c.file);
        const std::string first = c.first.empty() ? domain.default_program()->to_string() : c.first;
        const std::string second = c.second.empty() ? first : c.second;
        const std::string goal = "shared_memo_differential(" + domain.module() + ", [\"" + first + "\", \"" + second +
                                 "\"], 1, 200, " + std::to_string(c.max_length) + ", [R1, R2], Known)";
        const auto found = golem_test::solutions(domain, "R1-R2-Known", goal);
        REQUIRE(found.size() == 1);
        INFO(c.file << ": " << found[0]);
        const std::size_t middle = found[0].find(")-");
        const std::size_t dash = found[0].rfind('-');
        const MemoReport a = parse(found[0].substr(0, middle + 1));
        const MemoReport b = parse(found[0].substr(middle + 2, dash - middle - 2));
        long known = -1;
        std::sscanf(found[0].c_str() + dash + 1, "%ld", &known);
        // both reports ok: every precondition and check the memos answered
        // agreed with running it
        CHECK(a.worlds == 200);
        CHECK(b.worlds == 200);
        // and the second memo started with the first one's answers
        CHECK(known > 0);
    }
}
