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

#include <algorithm>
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

/// The outcomes of one deterministic Prolog run (a check, a
/// precondition) from many worlds, by the questions it asked of each and
/// their answers: each inner node a question, each edge an answer, each
/// leaf an outcome.  Its nodes lie in one array, each beside the answer
/// that leads to it, and the values they keep in another: a walk down it
/// reads a few cache lines per question, and most paths were laid down in
/// one add(), one node after the other.
class DecisionTree {
public:
    DecisionTree() : nodes_(1) {}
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
        const Walking walking(&walks_);
        std::uint32_t at = 0;
        for (;;) {
            const Decision& d = nodes_[at];
            if (d.outcome != Decision::kNoOutcome) return d.outcome == 1;
            if (!d.asks) return std::nullopt;
            const Value* bound_values = values_.data() + d.question_at;
            if (d.ground) {  // a ground atom: no need for all of its fluent's
                const std::optional<bool> holds = world.ground(d.fluent, bound_values);
                if (!holds) return std::nullopt;
                at = d.ground_child[*holds ? 1 : 0];
            } else {
                const AtomList* list = world.list(d.fluent);
                if (!list) return std::nullopt;
                at = follow_list(d, *list, bound_values);
            }
            if (at == kNone) return std::nullopt;
        }
    }

    /// Remembers that a run whose world answered `reads` ended so.
    void add(const std::vector<Read>& reads, bool outcome) {
        // (an add while a walk asks the world would move the nodes and
        // values under it; not remembering a run is always sound)
        if (inconsistent_ || kept_ > kMaxKeptValues || walks_ > 0) return;
        std::uint32_t at = 0;
        for (const Read& r : reads) {
            if (nodes_[at].outcome != Decision::kNoOutcome) {
                if (nodes_[at].outcome != static_cast<std::int8_t>(outcome)) inconsistent_ = true;  // not deterministic
                return;                                                                              // known already
            }
            if (!nodes_[at].asks) {
                ask(at, r);
            } else if (!same_question(nodes_[at], r)) {
                inconsistent_ = true;  // two runs on equal answers asked apart: not deterministic
                return;
            }
            const std::uint32_t h = answer_hash(r.answer.data(), r.answer.size(), r.count);
            std::uint32_t next = nodes_[at].first_child;
            while (next != kNone && !same_answer(nodes_[next], h, r)) next = nodes_[next].next_sibling;
            if (next == kNone) next = add_child(at, h, r);
            at = next;
        }
        Decision& leaf = nodes_[at];
        if (leaf.asks || (leaf.outcome != Decision::kNoOutcome && leaf.outcome != static_cast<std::int8_t>(outcome))) {
            inconsistent_ = true;  // another run on the same answers went on asking, or ended otherwise
            return;
        }
        leaf.outcome = static_cast<std::int8_t>(outcome);
    }

private:
    static constexpr std::uint32_t kNone = UINT32_MAX;

    /// Counts a walk for as long as it lasts.
    class Walking {
    public:
        explicit Walking(int* walks) : walks_(walks) { ++*walks_; }
        ~Walking() { --*walks_; }
        Walking(const Walking&) = delete;
        Walking& operator=(const Walking&) = delete;

    private:
        int* walks_;
    };

    /// One node, with the answer on the edge from its parent (48 bytes).
    struct Decision {
        static constexpr std::int8_t kNoOutcome = -1;
        // The answer that leads here: its hash (the low 32 bits), how
        // many atoms matched, and their unbound arguments
        // (values_[answer_at...]).
        std::uint32_t answer_hash = 0;
        std::uint32_t answer_count = 0;
        std::uint32_t answer_at = 0;
        std::uint32_t answer_size = 0;
        std::uint32_t next_sibling = kNone;
        std::uint32_t first_child = kNone;
        // An inner node's question: fluent, which arguments are bound
        // (bit a for argument a), and to what (values_[question_at...]).
        std::uint32_t fluent = 0;
        std::uint32_t question_at = 0;
        // A ground question's children, for "does not hold" and "holds".
        std::array<std::uint32_t, 2> ground_child{kNone, kNone};
        std::uint16_t bound = 0;
        std::uint8_t arity = 0;
        bool ground = false;  // arity > 0 and every argument bound
        bool asks = false;    // an inner node
        std::int8_t outcome = kNoOutcome;  // a leaf: how the runs that got here ended (0, 1)
    };
    static_assert(sizeof(Decision) == 48, "a decision in less than a cache line");

    /// The hash of an answer: `count` atoms matched, with these unbound
    /// arguments (computed as they are met, in outcome()).
    static std::uint32_t answer_hash(const Value* values, std::size_t size, std::size_t count) {
        std::size_t h = 17;
        for (std::size_t i = 0; i < size; ++i) h = internal::combine(h, values[i].hash());
        return static_cast<std::uint32_t>(internal::combine(h, count));
    }

    /// The child for what `list` answers to d's question (bound_values its
    /// bound arguments), matching as read_of() reads.
    std::uint32_t follow_list(const Decision& d, const AtomList& list, const Value* bound_values) const {
        const std::size_t arity = d.arity;
        const auto matches = [&](const Value* t) {
            for (std::size_t a = 0, v = 0; a < arity; ++a)
                if ((d.bound >> a) & 1u) {
                    if (!(bound_values[v++] == t[a])) return false;
                }
            return true;
        };
        std::size_t count = 0, size = 0, h = 17;
        if (arity == 0) {
            count = list.count();
        } else {
            for (std::size_t i = 0; i < list.count(); ++i) {
                const Value* t = list.tuple(i);
                if (!matches(t)) continue;
                ++count;
                for (std::size_t a = 0; a < arity; ++a)
                    if (!((d.bound >> a) & 1u)) {
                        h = internal::combine(h, t[a].hash());
                        ++size;
                    }
            }
        }
        const auto hash = static_cast<std::uint32_t>(internal::combine(h, count));
        for (std::uint32_t c = d.first_child; c != kNone; c = nodes_[c].next_sibling) {
            const Decision& child = nodes_[c];
            if (child.answer_hash != hash || child.answer_count != count || child.answer_size != size) continue;
            // the same hash: compare the arguments themselves (a fluent
            // without arguments has none: its count is its answer)
            const Value* kept = values_.data() + child.answer_at;
            bool same = true;
            for (std::size_t i = 0; arity > 0 && i < list.count() && same; ++i) {
                const Value* t = list.tuple(i);
                if (!matches(t)) continue;
                for (std::size_t a = 0; a < arity && same; ++a)
                    if (!((d.bound >> a) & 1u)) same = *kept++ == t[a];
            }
            if (same) return c;
        }
        return kNone;
    }

    bool same_question(const Decision& d, const Read& r) const {
        if (d.fluent != r.fluent || d.arity != r.bound.size()) return false;
        std::size_t v = 0;
        for (std::size_t a = 0; a < r.bound.size(); ++a) {
            if (((d.bound >> a) & 1u) != (r.bound[a] != 0 ? 1u : 0u)) return false;
            if (r.bound[a] != 0) ++v;
        }
        return v == r.values.size() && std::equal(r.values.begin(), r.values.end(), values_.begin() + d.question_at);
    }

    bool same_answer(const Decision& d, std::uint32_t h, const Read& r) const {
        return d.answer_hash == h && d.answer_count == r.count && d.answer_size == r.answer.size() &&
               std::equal(r.answer.begin(), r.answer.end(), values_.begin() + d.answer_at);
    }

    /// Makes node `at` ask r's question.
    void ask(std::uint32_t at, const Read& r) {
        const std::uint32_t question_at = keep(r.values);
        Decision& d = nodes_[at];
        d.asks = true;
        d.fluent = r.fluent;
        d.arity = static_cast<std::uint8_t>(r.bound.size());
        for (std::size_t a = 0; a < r.bound.size(); ++a)
            if (r.bound[a] != 0) d.bound = static_cast<std::uint16_t>(d.bound | (1u << a));
        d.question_at = question_at;
        d.ground = d.arity > 0 && r.values.size() == d.arity;
    }

    /// A new child of node `at`, for r's answer (hash h).
    std::uint32_t add_child(std::uint32_t at, std::uint32_t h, const Read& r) {
        Decision child;
        child.answer_hash = h;
        child.answer_count = static_cast<std::uint32_t>(r.count);
        child.answer_at = keep(r.answer);
        child.answer_size = static_cast<std::uint32_t>(r.answer.size());
        child.next_sibling = nodes_[at].first_child;
        const auto index = static_cast<std::uint32_t>(nodes_.size());
        nodes_.push_back(child);
        Decision& parent = nodes_[at];
        parent.first_child = index;
        if (parent.ground && r.answer.empty() && r.count <= 1) parent.ground_child[r.count] = index;
        ++kept_;
        return index;
    }

    /// Keeps a copy of values, its atoms alive as long as the tree; where
    /// the copy begins in values_.
    std::uint32_t keep(const std::vector<Value>& values) {
        const auto at = static_cast<std::uint32_t>(values_.size());
        for (const Value& v : values) {
            Value k;
            k.kind = v.kind;
            k.word = v.word;
            k.text = v.text;
            if (k.kind == Value::Kind::Atom) {
                PL_register_atom(static_cast<atom_t>(k.word));
                registered_.push_back(static_cast<atom_t>(k.word));
            }
            values_.push_back(std::move(k));
        }
        kept_ += values.size();
        return at;
    }

    std::vector<Decision> nodes_;  // [0]: the root
    std::vector<Value> values_;
    std::vector<atom_t> registered_;
    std::size_t kept_ = 0;
    bool inconsistent_ = false;
    mutable int walks_ = 0;  // walks under way (a world's answer may run Prolog, which may come back)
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
