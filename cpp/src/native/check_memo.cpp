// Internal: failed checks remembered by what they read (issue 13).
//
// The fast recovery search runs, for each world it tests, the rest of the
// program off-line: a deterministic Prolog run whose only input from the
// world is the answers to the questions it asks of it (a fluent, some
// arguments bound: which atoms match, in the axioms' order).  Situations
// the run reaches from the world add nothing: their atoms follow from the
// world's.  So a world that gives the same answers to the same questions,
// asked in the same order, as a world whose check failed, fails too.
//
// The memo is a decision tree: each inner node one question, each edge
// one answer, each leaf a failed check.  A world walks down it by asking
// its own atoms, with store lookups and no Prolog; reaching a leaf, its
// check fails.  A check that used the store otherwise (a history, a
// search of its own), or raised an exception, is not remembered.
//
// Two more kinds of deterministic run are kept the same way, with both
// outcomes at the leaves: whether the search's action of a rank is
// possible in a world (its poss/2), and what a ground atom's axioms
// answer at do(A, S) for the action of a rank, by what they read of S
// (probe trees).  With these, a world do(A, S) is walked down the tree of
// failed checks before its situation is made (UnmadeWorld), and the
// search table's sweep (search.cpp) goes through an expanded world's
// actions without Prolog while the trees answer.
#include <SWI-Prolog.h>

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "native/check_memo.hpp"
#include "native/store_internal.hpp"

namespace golem::native {
namespace {

using internal::CheckRecording;
using internal::AtomList;
using internal::ListPtr;
using internal::Node;
using internal::Read;
using internal::Value;

/// The answers the tree keeps, at most (beyond, it stops growing).
constexpr std::size_t kMaxKeptValues = 4'000'000;

std::size_t answer_hash(const Read& r) {
    std::size_t h = internal::combine(17, r.count);
    for (const Value& v : r.answer) h = internal::combine(h, v.hash());
    return h;
}

/// One node of a decision tree.
struct Decision {
    std::optional<bool> outcome;  // a leaf: how the runs that got here ended
    bool asks = false;            // an inner node: question is what runs ask next here
    Read question;
    struct Edge {
        std::size_t hash;
        Read answer;
        std::unique_ptr<Decision> next;
    };
    std::vector<Edge> edges;

    Decision* follow(const Read& answer) const {
        const std::size_t h = answer_hash(answer);
        for (const Edge& e : edges)
            if (e.hash == h && e.answer.same_answer(answer)) return e.next.get();
        return nullptr;
    }
    /// follow() for the answer to a ground question (ground_read's),
    /// without making it.
    Decision* follow_ground(bool holds) const {
        const std::size_t count = holds ? 1 : 0;
        for (const Edge& e : edges)
            if (e.answer.count == count && e.answer.answer.empty()) return e.next.get();
        return nullptr;
    }
};

/// The outcomes of one deterministic Prolog run (a check, a
/// precondition) from many worlds, by the questions it asked of each and
/// their answers: each inner node a question, each edge an answer, each
/// leaf an outcome.
class DecisionTree {
public:
    DecisionTree() = default;
    DecisionTree(const DecisionTree&) = delete;
    DecisionTree& operator=(const DecisionTree&) = delete;
    DecisionTree(DecisionTree&&) = default;
    ~DecisionTree() {
        for (atom_t a : registered_) PL_unregister_atom(a);
    }

    /// The outcome of a run from the world, when it answers as the world
    /// of a remembered run did; World answers ground questions (ground)
    /// and gives a fluent's atoms (list).  Empty when it does not, or with
    /// an exception pending when answering raised one.
    template <typename World>
    std::optional<bool> outcome(World& world) const {
        if (inconsistent_) return std::nullopt;
        const Decision* d = &root_;
        for (;;) {
            if (d->outcome) return d->outcome;
            if (!d->asks) return std::nullopt;
            const Read& q = d->question;
            const std::size_t arity = q.bound.size();
            if (arity > 0 && q.values.size() == arity) {  // a ground atom: no need for all of its fluent's
                const std::optional<bool> holds = world.ground(q.fluent, q.values.data());
                if (!holds) return std::nullopt;
                d = d->follow_ground(*holds);
                if (d == nullptr) return std::nullopt;
                continue;
            }
            const AtomList* list = world.list(q.fluent);
            if (!list) return std::nullopt;
            Value query[internal::kMaxFluentArity];
            bool bound[internal::kMaxFluentArity] = {};
            for (std::size_t a = 0, v = 0; a < arity; ++a)
                if (q.bound[a] != 0) {
                    bound[a] = true;
                    query[a] = q.values[v++];
                }
            const Read answer = internal::read_of(*list, q.fluent, arity, query, bound);
            d = d->follow(answer);
            if (d == nullptr) return std::nullopt;
        }
    }

    /// Remembers that a run whose world answered `reads` ended so.
    void add(const std::vector<Read>& reads, bool outcome) {
        if (inconsistent_ || kept_ > kMaxKeptValues) return;
        Decision* d = &root_;
        for (const Read& r : reads) {
            if (d->outcome) {
                if (*d->outcome != outcome) inconsistent_ = true;  // not deterministic
                return;                                            // known already
            }
            if (!d->asks) {
                d->asks = true;
                d->question.fluent = r.fluent;
                d->question.bound = r.bound;
                d->question.values = keep(r.values);
            } else if (!d->question.same_question(r)) {
                inconsistent_ = true;  // two runs on equal answers asked apart: not deterministic
                return;
            }
            Decision* next = d->follow(r);
            if (next == nullptr) {
                Decision::Edge edge{answer_hash(r), Read{}, std::make_unique<Decision>()};
                edge.answer.count = r.count;
                edge.answer.answer = keep(r.answer);
                next = edge.next.get();
                d->edges.push_back(std::move(edge));
            }
            d = next;
        }
        if (d->asks || (d->outcome && *d->outcome != outcome)) {
            inconsistent_ = true;  // another run on the same answers went on asking, or ended otherwise
            return;
        }
        d->outcome = outcome;
    }

private:
    /// A copy of values that keeps their atoms alive as long as the tree.
    std::vector<Value> keep(const std::vector<Value>& values) {
        std::vector<Value> kept;
        kept.reserve(values.size());
        for (const Value& v : values) {
            Value k;
            k.kind = v.kind;
            k.word = v.word;
            k.text = v.text;
            if (k.kind == Value::Kind::Atom) {
                PL_register_atom(static_cast<atom_t>(k.word));
                registered_.push_back(static_cast<atom_t>(k.word));
            }
            kept.push_back(std::move(k));
        }
        kept_ += kept.size() + 1;
        return kept;
    }

    Decision root_;
    std::vector<atom_t> registered_;
    std::size_t kept_ = 0;
    bool inconsistent_ = false;
};

/// A ground atom (atoms and numbers) and an action's rank: what a probe
/// tree is for.
struct ProbeKey {
    std::uint32_t rank = 0;
    std::uint32_t fluent = 0;
    std::uint8_t arity = 0;
    std::array<std::uint8_t, internal::kMaxFluentArity> kinds{};
    std::array<std::uintptr_t, internal::kMaxFluentArity> words{};
    bool operator==(const ProbeKey& o) const {
        return rank == o.rank && fluent == o.fluent && arity == o.arity && kinds == o.kinds && words == o.words;
    }
};
struct ProbeKeyHash {
    std::size_t operator()(const ProbeKey& k) const {
        std::size_t h = internal::combine(k.rank, k.fluent);
        for (std::size_t a = 0; a < k.arity; ++a) h = internal::combine(internal::combine(h, k.kinds[a]), k.words[a]);
        return h;
    }
};

}  // namespace

/// What the preconditions and the axioms of an action table's actions
/// answered, by what they read: whether the action of a rank is
/// possible, and what a ground atom's axioms answer after it (probe
/// trees).  Unlike failed checks, these depend on the domain alone, not on
/// the remaining program, so every search that shares the action table
/// (search.cpp) may use them.
struct ActionAnswers {
    ActionAnswers() = default;
    ActionAnswers(const ActionAnswers&) = delete;
    ActionAnswers& operator=(const ActionAnswers&) = delete;
    ~ActionAnswers() {
        for (const auto& entry : probes) release_key(entry.first);
    }

    /// The probe tree for key, made if need be (null: no more are kept).
    DecisionTree* probe_tree(const ProbeKey& key) {
        const auto found = probes.find(key);
        if (found != probes.end()) return &found->second;
        if (probes.size() >= kMaxProbeTrees) return nullptr;
        // The key's atoms must outlive the searches it serves: an atom
        // collected after one search and its handle reused would find
        // another atom's tree in a later one.
        for (std::size_t a = 0; a < key.arity; ++a)
            if (key.kinds[a] == static_cast<std::uint8_t>(Value::Kind::Atom)) PL_register_atom(static_cast<atom_t>(key.words[a]));
        return &probes.emplace(key, DecisionTree{}).first->second;
    }

    /// The probe trees kept, at most.
    static constexpr std::size_t kMaxProbeTrees = 100'000;
    std::vector<std::unique_ptr<DecisionTree>> possible;  // by rank: asked for every candidate action
    std::unordered_map<ProbeKey, DecisionTree, ProbeKeyHash> probes;

private:
    static void release_key(const ProbeKey& key) {
        for (std::size_t a = 0; a < key.arity; ++a)
            if (key.kinds[a] == static_cast<std::uint8_t>(Value::Kind::Atom)) PL_unregister_atom(static_cast<atom_t>(key.words[a]));
    }
};

/// Where an action table keeps its ActionAnswers between searches.  A
/// search borrows them whole and gives them back at its end, so that it
/// reads and adds to them with no lock; a search that runs while another
/// has them borrowed gets fresh ones.
class ActionAnswersShelf {
public:
    /// The answers kept, unless they are full: a long run's later searches
    /// must be able to learn too, so full ones are dropped for fresh ones.
    std::unique_ptr<ActionAnswers> borrow() {
        std::unique_ptr<ActionAnswers> answers;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            answers = std::move(kept_);
        }
        if (!answers || answers->probes.size() >= ActionAnswers::kMaxProbeTrees) return std::make_unique<ActionAnswers>();
        return answers;
    }
    /// Keeps answers given back, unless other answers were given back first.
    void give_back(std::unique_ptr<ActionAnswers> answers) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!kept_) kept_ = std::move(answers);
    }

private:
    std::mutex mutex_;
    std::unique_ptr<ActionAnswers> kept_;
};

std::shared_ptr<ActionAnswersShelf> new_action_answers_shelf() { return std::make_shared<ActionAnswersShelf>(); }

/// The failed checks of one search (one remaining program, one context),
/// and what its candidate actions' preconditions and axioms answer, by
/// rank: borrowed from the action table's shelf when the search has one.
class CheckMemo {
public:
    explicit CheckMemo(std::shared_ptr<ActionAnswersShelf> shelf)
        : shelf_(std::move(shelf)), answers_(shelf_ ? shelf_->borrow() : std::make_unique<ActionAnswers>()) {}
    ~CheckMemo() {
        if (shelf_) shelf_->give_back(std::move(answers_));
    }
    CheckMemo(const CheckMemo&) = delete;
    CheckMemo& operator=(const CheckMemo&) = delete;

    /// Whether the world answers as the world of a failed check did.
    template <typename World>
    bool fails(World& world) const {
        return checks_.outcome(world) == std::optional<bool>(false);
    }
    void add_failure(const std::vector<Read>& reads) { checks_.add(reads, false); }

    /// Whether the action of rank `rank` is possible in the world, when it
    /// answers as a world where that was found did.
    template <typename World>
    std::optional<bool> possible(std::uint32_t rank, World& world) const {
        const auto& trees = answers_->possible;
        if (rank >= trees.size() || !trees[rank]) return std::nullopt;
        return trees[rank]->outcome(world);
    }
    void add_possible(std::uint32_t rank, const std::vector<Read>& reads, bool possible) {
        constexpr std::uint32_t kMostRanks = 1u << 24;  // far more actions than any table has
        auto& trees = answers_->possible;
        if (rank >= kMostRanks) return;
        if (rank >= trees.size()) trees.resize(rank + 1);
        if (!trees[rank]) trees[rank] = std::make_unique<DecisionTree>();
        trees[rank]->add(reads, possible);
    }

    /// What a ground atom's axioms answer at do(A, W) for the action A of
    /// rank `rank`, by what they read of W (null: no more are kept).
    DecisionTree* probe_tree(std::uint32_t rank, std::uint32_t fluent, std::size_t arity, const Value* query) {
        ProbeKey key;
        key.rank = rank;
        key.fluent = fluent;
        key.arity = static_cast<std::uint8_t>(arity);
        for (std::size_t a = 0; a < arity; ++a) {
            key.kinds[a] = static_cast<std::uint8_t>(query[a].kind);
            key.words[a] = query[a].word;
        }
        return answers_->probe_tree(key);
    }

private:
    DecisionTree checks_;
    std::shared_ptr<ActionAnswersShelf> shelf_;  // null: the answers are this search's own
    std::unique_ptr<ActionAnswers> answers_;
};

namespace {

/// A made situation, asked as the store answers.
struct MadeWorld {
    Node* node;
    std::optional<bool> ground(std::uint32_t f, const Value* query) const {
        return internal::ground_holds(node, f, query);
    }
    const AtomList* list(std::uint32_t f) const { return internal::list_at(node, f); }
};

/// do(action, parent), not made: asked its ground atoms by their axioms
/// alone, as the made situation would be at first (ground_holds_after),
/// and otherwise its fluents' atoms computed as the made one's would be;
/// what it cannot answer so (its parent's atoms not all known), it does
/// not.
struct UnmadeWorld {
    Node* parent;
    ActionTerm* action;
    /// With the action's rank in the search, the memo's probe trees answer
    /// what the axioms answered for worlds that read alike, and learn.
    CheckMemo* memo = nullptr;
    std::optional<std::uint32_t> rank;
    std::uint32_t probes = 0;
    /// The fluents' atoms computed so far, by fluent: a few at most (a
    /// hash map cost more to make and ask than the rest of most walks).
    std::vector<std::pair<std::uint32_t, ListPtr>> lists;
    const AtomList* computed(std::uint32_t f) const {
        for (const auto& [fluent, atoms] : lists)
            if (fluent == f) return atoms.get();
        return nullptr;
    }
    std::optional<bool> ground(std::uint32_t f, const Value* query) {
        if (const AtomList* known = computed(f)) return known->contains(query);
        DecisionTree* tree = rank && internal::may_probe_after(parent, f, query)
                                 ? memo->probe_tree(*rank, f, PL_functor_arity(parent->domain->fluents[f]), query)
                                 : nullptr;
        if (tree != nullptr) {
            MadeWorld before{parent};
            if (const std::optional<bool> known = tree->outcome(before)) {
                internal::note_remembered_atom();
                return known;
            }
            if (PL_exception(0) != 0) return std::nullopt;
        }
        const term_t a = action->get();
        if (a == 0) return std::nullopt;
        std::vector<Read> reads;
        bool tainted = false;
        const std::optional<bool> holds = internal::ground_holds_after(
            parent, a, f, query, &probes, tree != nullptr ? &reads : nullptr, &tainted);
        if (holds) {
            if (tree != nullptr && !tainted) tree->add(reads, *holds);
            return holds;
        }
        if (PL_exception(0) != 0) return std::nullopt;
        // past the probes a made situation answers by its fluent's atoms
        const AtomList* atoms = list(f);
        if (atoms == nullptr) return std::nullopt;
        return atoms->contains(query);
    }
    const AtomList* list(std::uint32_t f) {
        if (const AtomList* known = computed(f)) return known;
        const term_t a = action->get();
        if (a == 0) return nullptr;
        ListPtr atoms = internal::list_after(parent, a, f);
        if (!atoms) return nullptr;
        lists.emplace_back(f, std::move(atoms));
        return lists.back().second.get();
    }
};

struct Memos {
    std::mutex mutex;
    std::unordered_map<std::int64_t, std::unique_ptr<CheckMemo>> open;
    std::int64_t next = 1;
};

Memos& memos() {
    static Memos m;
    return m;
}

CheckMemo* memo(term_t handle) {
    int64_t id = 0;
    if (!PL_get_int64(handle, &id)) return nullptr;
    std::lock_guard<std::mutex> lock(memos().mutex);
    const auto found = memos().open.find(id);
    return found == memos().open.end() ? nullptr : found->second.get();
}

/// The recording a thread keeps while a check runs, and how many checks
/// began inside the recorded one (they are part of it, not recorded
/// apart).
struct ThreadRecording {
    CheckRecording recording;
    CheckMemo* memo = nullptr;
    std::optional<std::uint32_t> rank;  // recording whether the action of this rank is possible
    int nested = 0;
};

ThreadRecording& thread_recording() {
    thread_local ThreadRecording t;
    return t;
}

foreign_t begin_memo(std::shared_ptr<ActionAnswersShelf> shelf, term_t handle) {
    std::int64_t id = 0;
    {
        std::lock_guard<std::mutex> lock(memos().mutex);
        id = memos().next++;
        memos().open.emplace(id, std::make_unique<CheckMemo>(std::move(shelf)));
    }
    return PL_unify_int64(handle, id);
}

/// golem_native_memo_begin(-Memo): a new, empty memo of failed checks.
foreign_t pl_memo_begin(term_t handle) { return begin_memo(nullptr, handle); }

/// golem_native_memo_begin(+Search, -Memo): a new memo of failed checks
/// for the search table Search, with what the preconditions and axioms of
/// its actions answered in earlier searches sharing its action table.
foreign_t pl_memo_begin_for(term_t search, term_t handle) {
    std::shared_ptr<ActionAnswersShelf> shelf;
    if (!action_answers_shelf(search, &shelf)) return FALSE;
    return begin_memo(std::move(shelf), handle);
}

/// golem_native_memo_end(+Memo): forgets the memo.
foreign_t pl_memo_end(term_t handle) {
    int64_t id = 0;
    if (!PL_get_int64(handle, &id)) return FALSE;
    std::unique_ptr<CheckMemo> gone;
    std::lock_guard<std::mutex> lock(memos().mutex);
    const auto found = memos().open.find(id);
    if (found != memos().open.end()) {
        gone = std::move(found->second);
        memos().open.erase(found);
    }
    return TRUE;
}

/// golem_native_memo_fails(+Memo, +Node): semidet; Node's world answers
/// as the world of a check remembered failed did.
foreign_t pl_memo_fails(term_t handle, term_t node) {
    const CheckMemo* m = memo(handle);
    Node* n = nullptr;
    if (m == nullptr) return internal::raise("no such memo of checks");
    if (!internal::get_node(node, &n)) return internal::raise("not a native situation");
    MadeWorld world{n};
    return m->fails(world);
}

/// golem_native_memo_possible(+Memo, +Rank, +Node, -Possible): semidet;
/// Possible (true or false) is whether the action of rank Rank is
/// possible in Node's world, as the memo knows it (fails when it does
/// not).  The search table's sweep asks this in C++; this is for tests.
foreign_t pl_memo_possible(term_t handle, term_t rank, term_t node, term_t possible) {
    const CheckMemo* m = memo(handle);
    Node* n = nullptr;
    int r = 0;
    if (m == nullptr) return internal::raise("no such memo of checks");
    if (!PL_get_integer(rank, &r) || r < 0) return internal::raise("not an action's rank");
    if (!internal::get_node(node, &n)) return internal::raise("not a native situation");
    const std::optional<bool> known = known_possible(*m, static_cast<std::uint32_t>(r), n);
    return known && PL_unify_atom_chars(possible, *known ? "true" : "false");
}

/// golem_native_memo_fails_after(+Memo, +Node, +Action, +Rank): semidet;
/// the world of do(Action, Node), a situation not made, answers as the
/// world of a check remembered failed did, told by its parent's atoms
/// (false also when that cannot be told without making it).  Rank is
/// none, or the action's rank in the search (its axioms' answers are
/// then remembered by what they read of Node).
foreign_t pl_memo_fails_after(term_t handle, term_t node, term_t action, term_t rank) {
    CheckMemo* m = memo(handle);
    Node* n = nullptr;
    int r = 0;
    if (m == nullptr) return internal::raise("no such memo of checks");
    if (!internal::get_node(node, &n)) return internal::raise("not a native situation");
    std::optional<std::uint32_t> ranked;
    if (PL_get_integer(rank, &r) && r >= 0)
        ranked = static_cast<std::uint32_t>(r);
    else if (!PL_is_atom(rank))
        return internal::raise("not an action's rank");
    ActionTerm given(action);
    return fails_after(*m, n, given, ranked);
}

/// Starts recording what the run about to start from node reads of its
/// world: a check (no rank) or the precondition of the action of rank.
foreign_t start_recording(term_t handle, term_t node, std::optional<std::uint32_t> rank) {
    CheckMemo* m = memo(handle);
    Node* n = nullptr;
    if (m == nullptr) return internal::raise("no such memo of checks");
    if (!internal::get_node(node, &n)) return internal::raise("not a native situation");
    ThreadRecording& t = thread_recording();
    if (internal::check_recording() != nullptr) {
        ++t.nested;
        return TRUE;
    }
    t.recording = CheckRecording{};
    t.recording.root = n;
    t.memo = m;
    t.rank = rank;
    internal::check_recording() = &t.recording;
    return TRUE;
}

/// golem_native_memo_record(+Memo, +Node): what the check about to run
/// from Node reads of its world is recorded, until memo_recorded/2.
foreign_t pl_memo_record(term_t handle, term_t node) { return start_recording(handle, node, std::nullopt); }

/// golem_native_memo_record_possible(+Memo, +Node, +Rank): what the
/// precondition of the search's action of rank Rank (golem_search_table)
/// reads of Node's world is recorded, until memo_recorded/2.
foreign_t pl_memo_record_possible(term_t handle, term_t node, term_t rank) {
    int r = 0;
    if (!PL_get_integer(rank, &r) || r < 0) return internal::raise("not an action's rank");
    return start_recording(handle, node, static_cast<std::uint32_t>(r));
}

/// golem_native_memo_recorded(+Memo, ?Outcome): the run recorded since
/// memo_record/2 or memo_record_possible/3 ended.  When it read nothing
/// but its world, the memo remembers a check whose Outcome is fails, or
/// a precondition whose Outcome is holds or fails.  Any other Outcome
/// (unbound after an exception) forgets it.
foreign_t pl_memo_recorded(term_t handle, term_t outcome) {
    (void)handle;
    ThreadRecording& t = thread_recording();
    if (t.nested > 0) {
        --t.nested;
        return TRUE;
    }
    if (internal::check_recording() != &t.recording) return TRUE;
    internal::check_recording() = nullptr;
    char* text = nullptr;
    if (!t.recording.tainted && PL_get_atom_chars(outcome, &text)) {
        const std::string ended(text);
        if (t.rank && (ended == "holds" || ended == "fails"))
            t.memo->add_possible(*t.rank, t.recording.reads, ended == "holds");
        else if (!t.rank && ended == "fails")
            t.memo->add_failure(t.recording.reads);
    }
    t.recording = CheckRecording{};
    t.memo = nullptr;
    t.rank.reset();
    return TRUE;
}

}  // namespace

CheckMemo* find_check_memo(term_t handle) { return memo(handle); }

bool fails_after(CheckMemo& m, Node* parent, ActionTerm& action, std::optional<std::uint32_t> rank) {
    UnmadeWorld world{parent, &action, &m, rank, 0, {}};
    if (!m.fails(world)) return false;
    internal::note_unmade_failure();
    return true;
}

std::optional<bool> known_possible(const CheckMemo& m, std::uint32_t rank, Node* n) {
    MadeWorld world{n};
    return m.possible(rank, world);
}

void register_predicates_of_check_memo() {
    PL_register_foreign_in_module("golem_native", "golem_native_memo_begin", 1,
                                  reinterpret_cast<pl_function_t>(pl_memo_begin), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_memo_begin", 2,
                                  reinterpret_cast<pl_function_t>(pl_memo_begin_for), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_memo_end", 1,
                                  reinterpret_cast<pl_function_t>(pl_memo_end), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_memo_fails", 2,
                                  reinterpret_cast<pl_function_t>(pl_memo_fails), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_memo_fails_after", 4,
                                  reinterpret_cast<pl_function_t>(pl_memo_fails_after), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_memo_record", 2,
                                  reinterpret_cast<pl_function_t>(pl_memo_record), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_memo_possible", 4,
                                  reinterpret_cast<pl_function_t>(pl_memo_possible), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_memo_record_possible", 3,
                                  reinterpret_cast<pl_function_t>(pl_memo_record_possible), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_memo_recorded", 2,
                                  reinterpret_cast<pl_function_t>(pl_memo_recorded), 0);
}

}  // namespace golem::native
