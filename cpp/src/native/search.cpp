// Internal: canonical world states, for searches that must not look at
// the same world twice (golem_search: recovery, complete lookahead).
//
// Two situations are the same world when their primitive fluents have the
// same true atoms, whatever the order the axioms listed them in and the
// history that led there.  With symmetry classes (objects that nothing in
// the domain's axioms, static predicates or the program tells apart), two
// worlds that differ only by permuting the members of a class are the
// same too.  The canonical form renames each class's members in an order
// computed from the world itself (a member's signature: the atoms it is
// in, itself and other members blanked), ties broken by name.  Any such
// renaming is sound: equal canonical forms mean the worlds are images of
// each other under a permutation within classes.  A renaming that misses
// a symmetry only costs a repeated look.
#include <SWI-Prolog.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "native/check_memo.hpp"
#include "native/store.hpp"
#include "native/store_internal.hpp"

namespace golem::native {
namespace {

using internal::AtomList;
using internal::ListPtr;
using internal::Node;
using internal::Value;

/// One encoded argument: a kind and a payload.
struct Code {
    enum Kind : std::uint8_t { Atom, Integer, Compound, Member, Self, Class };
    std::uint8_t kind;
    std::uint64_t payload;
    bool operator<(const Code& o) const { return kind != o.kind ? kind < o.kind : payload < o.payload; }
    bool operator==(const Code& o) const { return kind == o.kind && payload == o.payload; }
};

/// A fact's arguments: up to kInline of them kept in place (most fluents
/// have one or two), more on the heap.  A search copies and sorts many
/// facts per world it identifies, and a vector each allocated.
class Codes {
public:
    Codes() = default;
    Codes(const Codes& o) : size_(o.size_), in_place_(o.in_place_) {
        if (o.heap_) heap_ = std::make_unique<std::vector<Code>>(*o.heap_);
    }
    Codes& operator=(const Codes& o) {
        if (this != &o) {
            size_ = o.size_;
            in_place_ = o.in_place_;
            heap_ = o.heap_ ? std::make_unique<std::vector<Code>>(*o.heap_) : nullptr;
        }
        return *this;
    }
    Codes(Codes&&) noexcept = default;
    Codes& operator=(Codes&&) noexcept = default;

    void reserve(std::size_t n) {
        if (n > kInline) spilled().reserve(n);
    }
    void push_back(const Code& c) {
        if (size_ < kInline) {
            in_place_[size_] = c;
        } else {
            if (size_ == kInline) spilled().assign(in_place_.begin(), in_place_.end());
            heap_->push_back(c);
        }
        ++size_;
    }
    std::size_t size() const { return size_; }
    Code* begin() { return size_ <= kInline ? in_place_.data() : heap_->data(); }
    Code* end() { return begin() + size_; }
    const Code* begin() const { return size_ <= kInline ? in_place_.data() : heap_->data(); }
    const Code* end() const { return begin() + size_; }
    bool operator==(const Codes& o) const { return size_ == o.size_ && std::equal(begin(), end(), o.begin()); }
    bool operator<(const Codes& o) const { return std::lexicographical_compare(begin(), end(), o.begin(), o.end()); }

private:
    std::vector<Code>& spilled() {
        if (!heap_) heap_ = std::make_unique<std::vector<Code>>();
        return *heap_;
    }
    static constexpr std::size_t kInline = 3;
    std::uint32_t size_ = 0;
    std::array<Code, kInline> in_place_{};
    std::unique_ptr<std::vector<Code>> heap_;  // past kInline codes (a pointer: most facts never need it)
};

/// An atom of the world: its fluent and arguments.
struct Fact {
    std::uint32_t fluent;
    Codes args;
    bool operator<(const Fact& o) const { return fluent != o.fluent ? fluent < o.fluent : args < o.args; }
    bool operator==(const Fact& o) const { return fluent == o.fluent && args == o.args; }
};

/// Each class member's signature in a world: the facts it is in, itself
/// and the other members blanked, sorted.  One sorted array of (member,
/// fact) for all members, kept and refilled world after world: a map of
/// vectors allocated a node and a vector per member of every world.
class Signatures {
public:
    struct Entry {
        std::uint64_t member;
        Fact fact;
        bool operator<(const Entry& o) const { return member != o.member ? member < o.member : fact < o.fact; }
    };
    /// One member's signature (empty for a member in no fact).
    struct Span {
        const Entry* first = nullptr;
        const Entry* last = nullptr;
        bool operator==(const Span& o) const {
            return last - first == o.last - o.first &&
                   std::equal(first, last, o.first, [](const Entry& a, const Entry& b) { return a.fact == b.fact; });
        }
        bool operator!=(const Span& o) const { return !(*this == o); }
        /// Whether no fact of the member's names another member.
        bool alone() const {
            return std::none_of(first, last, [](const Entry& e) {
                return std::any_of(e.fact.args.begin(), e.fact.args.end(),
                                   [](const Code& c) { return c.kind == Code::Class; });
            });
        }
        bool operator<(const Span& o) const {
            return std::lexicographical_compare(first, last, o.first, o.last,
                                                [](const Entry& a, const Entry& b) { return a.fact < b.fact; });
        }
        /// A hash of the facts (equal spans have equal ones).
        std::size_t hash() const {
            std::size_t h = internal::combine(0, static_cast<std::size_t>(last - first));
            for (const Entry* e = first; e != last; ++e) {
                h = internal::combine(h, e->fact.fluent);
                for (const Code& c : e->fact.args) h = internal::combine(internal::combine(h, c.kind), c.payload);
            }
            return h;
        }
    };

    void clear() { entries_.clear(); }
    void add(std::uint64_t member, Fact fact) { entries_.push_back({member, std::move(fact)}); }
    /// Sorts the entries by member, then fact.  Members are numbered
    /// (class, rank), first[c] being class c's first place in that order
    /// and first.back() the number of members: a count per member places
    /// the entries, and each member's few facts are sorted alone.  (A sort
    /// of the whole array compared hundred-byte entries n log n times, and
    /// the entries grow with the objects.)
    void sort(const std::vector<std::size_t>& first) {
        const auto place = [&first](const Entry& e) {
            return first[e.member >> 32] + static_cast<std::size_t>(e.member & 0xffffffffULL);
        };
        ends_.assign(first.back() + 1, 0);
        for (const Entry& e : entries_) ++ends_[place(e) + 1];
        for (std::size_t m = 1; m < ends_.size(); ++m) ends_[m] += ends_[m - 1];  // where each member's start
        sorted_.resize(entries_.size());
        for (Entry& e : entries_) sorted_[ends_[place(e)]++] = std::move(e);  // ... and now end
        std::size_t begin = 0;
        for (std::size_t end : ends_) {
            if (end - begin > 1)
                std::sort(sorted_.begin() + static_cast<std::ptrdiff_t>(begin),
                          sorted_.begin() + static_cast<std::ptrdiff_t>(end),
                          [](const Entry& a, const Entry& b) { return a.fact < b.fact; });
            begin = std::max(begin, end);
        }
        entries_.swap(sorted_);
    }
    /// The signatures of class c's members, in order, after sort(first):
    /// read off where each member's entries end.
    void of_class(const std::vector<std::size_t>& first, std::uint32_t c, std::vector<Span>* out) const {
        out->clear();
        for (std::size_t p = first[c]; p < first[c + 1]; ++p)
            out->push_back({entries_.data() + (p == 0 ? 0 : ends_[p - 1]), entries_.data() + ends_[p]});
    }

private:
    std::vector<Entry> entries_;
    std::vector<Entry> sorted_;     // sort()'s buffer, kept from world to world
    std::vector<std::size_t> ends_;  // by member's place: where its entries end (sort())
};

/// An action's name and encoded arguments, as a hash key (at most
/// kMaxArity arguments: actions with more are never pruned).
constexpr std::size_t kMaxArity = 8;
struct ActionKey {
    atom_t name = 0;
    std::size_t arity = 0;
    std::array<Code, kMaxArity> args{};
    bool operator==(const ActionKey& o) const {
        if (name != o.name || arity != o.arity) return false;
        for (std::size_t i = 0; i < arity; ++i)
            if (!(args[i] == o.args[i])) return false;
        return true;
    }
};
struct ActionKeyHash {
    std::size_t operator()(const ActionKey& k) const {
        std::size_t h = internal::combine(k.name, k.arity);
        for (std::size_t i = 0; i < k.arity; ++i) h = internal::combine(internal::combine(h, k.args[i].kind), k.args[i].payload);
        return h;
    }
};

/// A domain's ground primitive actions in declaration order, encoded for
/// one set of symmetry classes.  Built once and shared by every search
/// of that domain with those classes (see ActionTables).
class ActionTable {
public:
    struct Action {
        ActionKey key;
        bool rankable = true;  ///< arity at most kMaxArity
        record_t record = nullptr;
    };
    ActionTable() = default;
    ~ActionTable() {
        for (auto& a : actions) PL_erase(a.record);
    }
    ActionTable(const ActionTable&) = delete;
    ActionTable& operator=(const ActionTable&) = delete;

    std::vector<Action> actions;
    std::unordered_map<ActionKey, std::size_t, ActionKeyHash> ranks;
    /// What the actions' preconditions and axioms answered, by rank, kept
    /// between the searches (check_memo.cpp).
    std::shared_ptr<ActionAnswersShelf> answers = new_action_answers_shelf();

    /// How a world's interchangeable members fall in groups (in class order).
    using Grouping = std::vector<std::vector<atom_t>>;
    using Ranks = std::shared_ptr<const std::vector<std::uint32_t>>;
    /// The ranks of the actions no earlier action dominates under a
    /// grouping (SearchTable::undominated), when worked out before by any
    /// search sharing the table: they depend on the table and the grouping
    /// alone, and working them out goes through every action.  Null if not.
    Ranks undominated(const Grouping& grouping) const {
        std::lock_guard<std::mutex> lock(undominated_mutex_);
        const auto known = undominated_.find(grouping);
        return known == undominated_.end() ? nullptr : known->second;
    }
    void keep_undominated(const Grouping& grouping, Ranks ranks) const {
        std::lock_guard<std::mutex> lock(undominated_mutex_);
        if (undominated_.size() >= kMaxGroupings) undominated_.clear();
        undominated_.emplace(grouping, std::move(ranks));
    }

private:
    /// Groupings kept, at most (the atoms in them are the classes', which
    /// the table's entry in ActionTables keeps registered).
    static constexpr std::size_t kMaxGroupings = 4096;
    mutable std::mutex undominated_mutex_;  // searches on several threads share a table
    mutable std::map<Grouping, Ranks> undominated_;
};

/// The action tables built so far, by domain module and classes.  A few
/// per domain (one per set of classes its programs give); the oldest
/// are dropped beyond kKept.
class ActionTables {
public:
    using Classes = std::vector<std::vector<atom_t>>;
    std::shared_ptr<const ActionTable> find(atom_t domain, const Classes& classes) {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const auto& e : entries_)
            if (e.domain == domain && e.classes == classes) return e.table;
        return nullptr;
    }
    void add(atom_t domain, const Classes& classes, std::shared_ptr<const ActionTable> table) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (entries_.size() >= kKept) entries_.erase(entries_.begin());
        // the key's atoms must not be reclaimed and reused while it is here
        PL_register_atom(domain);
        for (const auto& c : classes)
            for (atom_t a : c) PL_register_atom(a);
        entries_.push_back({domain, classes, std::move(table)});
    }

private:
    static constexpr std::size_t kKept = 32;
    struct Entry {
        atom_t domain;
        Classes classes;
        std::shared_ptr<const ActionTable> table;
    };
    std::mutex mutex_;
    std::vector<Entry> entries_;  // a dropped entry's atoms stay registered: a few words
};

ActionTables& action_tables() {
    static ActionTables tables;
    return tables;
}

/// Where the searches on this thread report progress (ProgressScope).
thread_local const std::function<void(const SearchProgress&)>* progress_sink = nullptr;
/// Whether the searches begun on this thread take all signature hashes to
/// be equal (SignatureHashesCollide).
thread_local bool signature_hashes_collide = false;

class SearchTable {
public:
    SearchTable(SearchProgress::Search kind, std::vector<std::vector<atom_t>> classes)
        : classes_(std::move(classes)),
          hashes_collide_(signature_hashes_collide),
          kind_(kind),
          began_(std::chrono::steady_clock::now()),
          reported_(began_) {
        std::size_t members = 0;
        for (std::uint32_t c = 0; c < classes_.size(); ++c) {
            class_first_.push_back(members);
            members += classes_[c].size();
            for (std::uint32_t r = 0; r < classes_[c].size(); ++r) {
                PL_register_atom(classes_[c][r]);
                member_of_.emplace(classes_[c][r], std::make_pair(c, r));
            }
        }
        class_first_.push_back(members);
    }
    ~SearchTable() {
        for (auto& c : classes_)
            for (atom_t a : c) PL_unregister_atom(a);
        for (const Expanded& e : expanded_) internal::release(e.node);
        for (record_t r : level_actions_) PL_erase(r);
    }
    SearchTable(const SearchTable&) = delete;
    SearchTable& operator=(const SearchTable&) = delete;

    /// Whether n's world is one this search has not seen (and notes it).
    /// False with an exception pending when the world cannot be computed.
    /// With a key (a program's text), the pair (key, world) is what is
    /// noted.  Each distinct world is kept once, however many keys it is
    /// met with: a keyed entry holds the key and the world's number.
    bool visit(Node* n, const std::string& key, bool* is_new) {
        const Seen* seen = seen_world(n);
        if (seen == nullptr) return false;
        canonical_.assign(seen->facts.begin(), seen->facts.end());
        canonicalize(seen->signatures, &canonical_);
        const std::uint32_t id = world_number(canonical_);
        if (key.empty()) {
            *is_new = !met_unkeyed_[id];
            met_unkeyed_[id] = true;
            return true;
        }
        std::string entry = key;
        entry.push_back('\0');
        entry.append(reinterpret_cast<const char*>(&id), sizeof id);
        *is_new = keyed_.insert(std::move(entry)).second;
        return true;
    }

    /// Counts one situation tested; how many so far.  Every so often,
    /// tells the thread's progress sink, if the search has run a second.
    std::size_t tick() {
        // golem verify ticks once per configuration, each far slower than a
        // world tested: every tick may report
        const std::size_t every = kind_ == SearchProgress::Search::Verify ? 1 : 512;
        if (++ticks_ % every == 0 && progress_sink != nullptr) report_progress();
        return ticks_;
    }
    /// The plan length the search is trying now.
    void set_depth(std::size_t depth) { depth_ = depth; }

    /// Where the action table keeps its actions' answers (null: no table).
    std::shared_ptr<ActionAnswersShelf> action_answers() const { return actions_ ? actions_->answers : nullptr; }

    /// Uses the action table built earlier for this domain and these
    /// classes, if there is one.
    bool use_cached_actions(atom_t domain) {
        actions_ = action_tables().find(domain, classes_);
        forget_by_rank();
        return actions_ != nullptr;
    }

    /// The domain's ground primitive actions in declaration order (their
    /// ranks), kept for later searches with the same classes.
    bool set_actions(atom_t domain, term_t list) {
        auto table = std::make_shared<ActionTable>();
        term_t tail = PL_copy_term_ref(list);
        term_t head = PL_new_term_ref();
        term_t arg = PL_new_term_ref();
        while (PL_get_list(tail, head, tail)) {
            ActionTable::Action a;
            size_t arity = 0;
            if (!PL_get_name_arity(head, &a.key.name, &arity)) return false;
            a.rankable = arity <= kMaxArity;
            a.key.arity = a.rankable ? arity : 0;
            for (size_t i = 1; i <= arity; ++i) {
                Value v;
                _PL_get_arg(i, head, arg);
                if (!internal::to_value(arg, &v)) return false;
                if (a.rankable) a.key.args[i - 1] = encode(v);
            }
            a.record = PL_record(head);
            if (a.rankable) table->ranks.emplace(a.key, table->actions.size());
            table->actions.push_back(a);
        }
        action_tables().add(domain, classes_, table);
        actions_ = std::move(table);
        forget_by_rank();
        return true;
    }

    /// Where a sweep of a world's candidate actions stopped.
    struct SweepStop {
        enum class Kind { done, nodes, seconds, ask_possible, check } kind = Kind::done;
        std::size_t index = 0;  // of the action among the candidates
        std::uint32_t rank = 0;
    };
    /// The budgets of a recovery search (golem_search:over_budget/3).
    struct Budgets {
        std::size_t nodes;  // 0: none
        double seconds;     // 0: none
        double start;       // when the search began, in get_time/1's seconds
    };

    /// Goes through n's candidate actions from index `from`, as
    /// golem_search:try_actions/9 goes through possible actions, for as
    /// long as it needs no Prolog (golem_search:sweep_actions/10): an action the memo knows impossible is passed; a possible
    /// one is counted against the budgets, and when the memo fails the
    /// world it leads to without making it, kept for the next level
    /// (unless `last_level`) and passed.  Stops at the first action
    /// whose precondition the memo does not know (ask_possible: the
    /// caller checks it, and goes on from it with from_possible), or
    /// whose world must be tested (check), at a budget, or at the end;
    /// `action` is then the stop's action.  False with an exception
    /// pending on an error.
    bool sweep(Node* n, CheckMemo& memo, std::int64_t expanded, bool last_level, const Budgets& budgets,
               std::size_t from, bool from_possible, SweepStop* stop, term_t action) {
        if (sweep_node_ != n->id) {
            std::vector<std::vector<atom_t>> found;
            if (!groups(n, &found)) return false;
            sweep_ranks_ = undominated(found);
            sweep_node_ = n->id;
        }
        const auto& actions = actions_->actions;
        const std::vector<std::uint32_t>& ranks = *sweep_ranks_;
        // One frame for the sweep, rewound every few candidates: a frame per
        // candidate cost a twentieth of a search's instructions, and a rewind
        // after each a twentieth of the rest (most candidates make nothing).
        // What the stopping candidate made is kept, as the caller reads it.
        constexpr std::size_t kRewindEvery = 32;
        fid_t fid = PL_open_foreign_frame();
        const auto failed = [fid] {  // an exception is pending
            PL_close_foreign_frame(fid);
            return false;
        };
        for (std::size_t i = from; i < ranks.size(); ++i) {
            if ((i - from) % kRewindEvery == kRewindEvery - 1) PL_rewind_foreign_frame(fid);
            const std::uint32_t rank = ranks[i];
            const auto stop_here = [&](SweepStop::Kind kind) {
                stop->kind = kind;
                stop->index = i;
                stop->rank = rank;
                const bool ok = PL_recorded(actions[rank].record, action) != 0;
                PL_close_foreign_frame(fid);
                return ok;
            };
            if (!(i == from && from_possible)) {
                const std::optional<bool> possible = known_possible(memo, rank, n);
                if (!possible) {
                    if (PL_exception(0) != 0) return failed();
                    return stop_here(SweepStop::Kind::ask_possible);
                }
                if (!*possible) continue;
            }
            const std::size_t count = tick();
            if (budgets.nodes != 0 && count > budgets.nodes) return stop_here(SweepStop::Kind::nodes);
            if (budgets.seconds > 0 && wall_seconds() - budgets.start > budgets.seconds)
                return stop_here(SweepStop::Kind::seconds);
            ActionTerm a(actions[rank].record);
            if (!fails_after(memo, n, a, rank)) {
                if (PL_exception(0) != 0) return failed();
                return stop_here(SweepStop::Kind::check);
            }
            if (!last_level && !add_ranked_entry(expanded, rank, a)) return failed();
        }
        PL_discard_foreign_frame(fid);
        stop->kind = SweepStop::Kind::done;
        return true;
    }

    static double wall_seconds() {
        return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    }

    /// The ranks of the actions no earlier action dominates when the
    /// world's members fall in groups `found`, ascending.  Which actions
    /// those are depends on the groups alone, and the worlds of the
    /// searches sharing an action table share a few groupings: each is
    /// worked out once per table.
    ActionTable::Ranks undominated(const ActionTable::Grouping& found) {
        if (ActionTable::Ranks known = actions_->undominated(found)) return known;
        // member code -> the codes of its group
        std::unordered_map<std::uint64_t, const std::vector<std::uint64_t>*> group_of;
        std::vector<std::vector<std::uint64_t>> codes(found.size());
        for (std::size_t g = 0; g < found.size(); ++g) {
            for (atom_t m : found[g]) {
                const auto& cr = member_of_.at(m);
                codes[g].push_back((std::uint64_t{cr.first} << 32) | cr.second);
            }
            for (std::uint64_t c : codes[g]) group_of.emplace(c, &codes[g]);
        }
        std::vector<std::uint32_t> ranks;
        const auto& actions = actions_->actions;
        for (std::size_t i = 0; i < actions.size(); ++i)
            if (group_of.empty() || !dominated(actions[i], i, group_of)) ranks.push_back(static_cast<std::uint32_t>(i));
        auto worked_out = std::make_shared<const std::vector<std::uint32_t>>(std::move(ranks));
        actions_->keep_undominated(found, worked_out);
        return worked_out;
    }

    /// The class members that are interchangeable in n's world itself:
    /// groups (in class order) of members such that swapping any two
    /// leaves the world as it is.  An action that names a member can then
    /// be replaced by the same action naming an earlier member of its
    /// group: it leads to the same world up to that swap.
    bool groups(Node* n, std::vector<std::vector<atom_t>>* out) {
        const Seen* seen = seen_world(n);
        if (seen == nullptr) return false;
        const std::vector<Fact>& facts = seen->facts;
        const Signatures& signatures = seen->signatures;
        FactsNaming naming;
        bool naming_made = false;
        for (std::uint32_t c = 0; c < classes_.size(); ++c) {
            // members with equal signatures, in class order
            std::vector<std::vector<std::uint32_t>> by_signature;
            std::vector<Signatures::Span> keys;
            signatures.of_class(class_first_, c, &spans_);
            for (std::uint32_t r = 0; r < classes_[c].size(); ++r) {
                const Signatures::Span sig = spans_[r];
                std::size_t g = 0;
                while (g < keys.size() && keys[g] != sig) ++g;
                if (g == keys.size()) {
                    keys.push_back(sig);
                    by_signature.emplace_back();
                }
                by_signature[g].push_back(r);
            }
            for (std::size_t g = 0; g < by_signature.size(); ++g) {
                const auto& candidates = by_signature[g];
                if (candidates.size() < 2) continue;
                // keep the members whose swap with the first leaves the world as it is
                std::vector<atom_t> group{classes_[c][candidates[0]]};
                if (keys[g].alone()) {
                    // Facts naming no other member, alike but for the member: a swap
                    // of two maps the one's facts onto the other's, and no fact names both.
                    for (std::size_t i = 1; i < candidates.size(); ++i) group.push_back(classes_[c][candidates[i]]);
                    out->push_back(std::move(group));
                    continue;
                }
                if (!naming_made) {
                    naming.index(facts);
                    naming_made = true;
                }
                for (std::size_t i = 1; i < candidates.size(); ++i)
                    if (swap_invariant(facts, naming, c, candidates[0], candidates[i]))
                        group.push_back(classes_[c][candidates[i]]);
                if (group.size() >= 2) out->push_back(std::move(group));
            }
        }
        return true;
    }

    // The levels of fast recovery's breadth-first search are kept here
    // rather than on Prolog's stacks, where the entries of a level of a
    // deep search were most of its memory.  A world expanded keeps its
    // situation and how it was reached; an entry of the next level is an
    // expanded world and an action (a number for the action's term).

    /// Notes the situation n as expanded, reached from expanded world
    /// `parent` (-1: n is the root) by action number `action`; its number,
    /// or -1 when `parent` is not an expanded world of this search.
    std::int64_t add_expanded(Node* n, std::int64_t parent, std::uint32_t action) {
        if (parent < -1 || parent >= static_cast<std::int64_t>(expanded_.size())) return -1;
        internal::retain(n);
        expanded_.push_back({n, parent, action});
        return static_cast<std::int64_t>(expanded_.size()) - 1;
    }
    /// Adds (expanded world, action) to the next level; false with an
    /// exception pending when the action cannot be recorded.
    bool add_entry(std::int64_t expanded, term_t action) {
        std::uint32_t number = 0;
        if (!action_number(action, &number)) return not_an_entry();
        return push_entry(expanded, number);
    }
    /// add_entry for the action of rank `rank` (term `action`), whose
    /// number is looked up once per search.
    bool add_ranked_entry(std::int64_t expanded, std::uint32_t rank, ActionTerm& action) {
        if (number_of_rank_.size() <= rank) number_of_rank_.resize(actions_->actions.size(), kUnnumbered);
        std::uint32_t& number = number_of_rank_[rank];
        if (number == kUnnumbered) {
            const term_t a = action.get();
            if (a == 0) return false;
            if (!action_number(a, &number)) return not_an_entry();
        }
        return push_entry(expanded, number);
    }
    /// The next level becomes the current one; how many entries it has.
    std::size_t start_level() {
        level_.swap(next_level_);
        next_level_.clear();
        next_level_.shrink_to_fit();
        return level_.size();
    }
    /// Entry i of the current level: its expanded world's number and
    /// situation, the action's number and term.
    bool entry(std::size_t i, term_t expanded, term_t parent_node, term_t action_number, term_t action) const {
        if (i >= level_.size()) return internal::raise("no such entry of the level");
        const Entry& e = level_[i];
        term_t recorded = PL_new_term_ref();
        return PL_unify_int64(expanded, e.expanded) && internal::unify_node(parent_node, expanded_[e.expanded].node) &&
               PL_unify_int64(action_number, e.action) && recorded_action(e.action, recorded) &&
               PL_unify(action, recorded);
    }
    /// The actions from the root to expanded world x, first first.
    bool plan(std::int64_t x, term_t out) const {
        if (x < -1 || x >= static_cast<std::int64_t>(expanded_.size())) return internal::raise("no such expanded world");
        term_t list = PL_new_term_ref();
        term_t action = PL_new_term_ref();
        PL_put_nil(list);
        for (; x >= 0 && expanded_[x].parent >= 0; x = expanded_[x].parent)
            if (!recorded_action(expanded_[x].action, action) || !PL_cons_list(list, action, list)) return false;
        return PL_unify(out, list);
    }

private:
    struct Expanded {
        Node* node;  // retained
        std::int64_t parent;
        std::uint32_t action;
    };
    struct Entry {
        std::uint32_t expanded;
        std::uint32_t action;
    };

    /// The action's number: equal terms get one number.
    bool action_number(term_t action, std::uint32_t* number) {
        size_t len = 0;
        char* external = PL_record_external(action, &len);
        if (external == nullptr) return false;
        std::string key(external, len);
        PL_erase_external(external);
        const auto found = action_numbers_.find(key);
        if (found != action_numbers_.end()) {
            *number = found->second;
            return true;
        }
        record_t record = PL_record(action);
        if (record == nullptr) return false;
        *number = static_cast<std::uint32_t>(level_actions_.size());
        level_actions_.push_back(record);
        action_numbers_.emplace(std::move(key), *number);
        return true;
    }
    /// Adds (expanded world, action number) to the next level; false with
    /// an exception pending when `expanded` is not an expanded world.
    bool push_entry(std::int64_t expanded, std::uint32_t number) {
        if (expanded < 0 || static_cast<std::size_t>(expanded) >= expanded_.size()) return not_an_entry();
        next_level_.push_back({static_cast<std::uint32_t>(expanded), number});
        return true;
    }
    static bool not_an_entry() { return internal::raise("not an expanded world and an action of this search"); }
    /// What was kept by action rank, when the actions change.
    void forget_by_rank() {
        sweep_node_ = 0;
        sweep_ranks_.reset();
        number_of_rank_.clear();
    }
    bool recorded_action(std::uint32_t number, term_t action) const {
        return number < level_actions_.size() && PL_recorded(level_actions_[number], action);
    }

    /// Whether swapping one of the action's members with another of its
    /// group gives an earlier action.
    bool dominated(const ActionTable::Action& a, std::size_t rank,
                   const std::unordered_map<std::uint64_t, const std::vector<std::uint64_t>*>& group_of) const {
        if (!a.rankable) return false;
        for (std::size_t i = 0; i < a.key.arity; ++i) {
            const Code& arg = a.key.args[i];
            if (arg.kind != Code::Member) continue;
            const auto g = group_of.find(arg.payload);
            if (g == group_of.end()) continue;
            for (std::uint64_t other : *g->second) {
                if (other == arg.payload) continue;
                ActionKey swapped = a.key;
                for (std::size_t j = 0; j < swapped.arity; ++j) {
                    Code& c = swapped.args[j];
                    if (c.kind == Code::Member)
                        c.payload = c.payload == arg.payload ? other : c.payload == other ? arg.payload : c.payload;
                }
                const auto r = actions_->ranks.find(swapped);
                if (r != actions_->ranks.end() && r->second < rank) return true;
            }
        }
        return false;
    }

    /// Which facts name each member: (member code, fact index), sorted,
    /// so that a swap is checked on the few facts it moves rather than on
    /// the whole world (a world of 30 blocks has some 90 facts, and a
    /// block of the table's 16 clear ones is in two of them).
    struct FactsNaming {
        std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;
        void index(const std::vector<Fact>& facts) {
            entries.clear();
            for (std::uint32_t i = 0; i < facts.size(); ++i)
                for (const Code& code : facts[i].args)
                    if (code.kind == Code::Member) entries.emplace_back(code.payload, i);
            std::sort(entries.begin(), entries.end());
        }
        /// The indices of the facts naming the member (one per time it is named).
        template <typename Each>
        bool all_of(std::uint64_t member, Each each) const {
            auto it = std::lower_bound(entries.begin(), entries.end(), std::make_pair(member, std::uint32_t{0}));
            for (; it != entries.end() && it->first == member; ++it)
                if (!each(it->second)) return false;
            return true;
        }
    };

    /// Whether swapping members a and b of class c maps the (sorted,
    /// unique) facts onto themselves.  The swap is its own inverse and
    /// leaves the facts naming neither member as they are, so it does
    /// when it maps each fact naming a or b (`naming` tells which) to one
    /// of the facts.
    static bool swap_invariant(const std::vector<Fact>& facts, const FactsNaming& naming, std::uint32_t c,
                               std::uint32_t a, std::uint32_t b) {
        const std::uint64_t x = (std::uint64_t{c} << 32) | a, y = (std::uint64_t{c} << 32) | b;
        const auto named = [x, y](const Code& code) {
            return code.kind == Code::Member && (code.payload == x || code.payload == y);
        };
        Fact swapped;
        const auto maps_to_a_fact = [&](std::uint32_t i) {
            const Fact& f = facts[i];
            swapped.fluent = f.fluent;
            swapped.args = f.args;
            for (Code& code : swapped.args)
                if (named(code)) code.payload = code.payload == x ? y : x;
            return std::binary_search(facts.begin(), facts.end(), swapped);
        };
        return naming.all_of(x, maps_to_a_fact) && naming.all_of(y, maps_to_a_fact);
    }

    /// Each member's signature: the facts it is in, itself and other
    /// members blanked (sorted).
    void member_signatures(const std::vector<Fact>& facts, Signatures* signatures) const {
        signatures->clear();
        for (const Fact& f : facts)
            for (const Code& c : f.args) {
                if (c.kind != Code::Member) continue;
                Fact blanked = f;
                for (Code& b : blanked.args) {
                    if (b.kind != Code::Member) continue;
                    b = b.payload == c.payload ? Code{Code::Self, 0} : Code{Code::Class, b.payload >> 32};
                }
                signatures->add(c.payload, std::move(blanked));
            }
        signatures->sort(class_first_);
    }

    Code encode(const Value& v) {
        switch (v.kind) {
            case Value::Kind::Atom: {
                const auto m = member_of_.find(static_cast<atom_t>(v.word));
                if (m != member_of_.end()) return {Code::Member, (std::uint64_t{m->second.first} << 32) | m->second.second};
                return {Code::Atom, v.word};
            }
            case Value::Kind::Integer: return {Code::Integer, v.word};
            case Value::Kind::Compound: {
                auto [it, inserted] = compounds_.emplace(*v.text, compounds_.size());
                return {Code::Compound, it->second};
            }
        }
        return {Code::Atom, 0};
    }

    /// Sorts facts that come fluent by fluent, in ascending fluents (a
    /// world's, each fluent's in its list's order; or a sorted world's,
    /// renamed).  A list is mostly in order already: a successor's is the
    /// parent's, less what the action ended, after what it began
    /// (frame_list), and in s0 the domain's objects come in the classes'
    /// order.  So a fluent's few facts out of place are moved into the
    /// sorted rest one by one, and only a fluent's with many is sorted.
    static void sort_by_fluent(std::vector<Fact>* facts) {
        constexpr std::size_t kFewOutOfPlace = 4;
        const auto begin = facts->begin();
        for (std::size_t b = 0, e = 0; b < facts->size(); b = e) {
            e = b + 1;
            std::size_t descents = 0;
            for (; e < facts->size() && (*facts)[e].fluent == (*facts)[b].fluent; ++e)
                descents += (*facts)[e] < (*facts)[e - 1] ? 1 : 0;
            if (descents == 0) continue;
            const auto first = begin + static_cast<std::ptrdiff_t>(b), last = begin + static_cast<std::ptrdiff_t>(e);
            if (descents > kFewOutOfPlace) {
                std::sort(first, last);
                continue;
            }
            for (auto it = first + 1; it != last; ++it)
                if (*it < *(it - 1)) std::rotate(std::upper_bound(first, it, *it), it, it + 1);
        }
    }

    /// Every true atom of every primitive fluent at n, each once, sorted.
    bool world(Node* n, std::vector<Fact>* facts) {
        const std::size_t fluents = n->domain->fluents.size();
        lists_.clear();
        std::size_t count = 0;
        for (std::size_t f = 0; f < fluents; ++f) {
            const AtomList* list = internal::list_at(n, f);
            if (!list) return false;
            lists_.push_back(list);
            count += list->count();
        }
        facts->reserve(count);
        for (std::size_t f = 0; f < fluents; ++f) {
            const AtomList* list = lists_[f];
            const std::size_t arity = list->arity();
            for (std::size_t i = 0; i < list->count(); ++i) {
                Fact fact{static_cast<std::uint32_t>(f), {}};
                fact.args.reserve(arity);
                if (arity > 0) {
                    const Value* t = list->tuple(i);
                    for (std::size_t a = 0; a < arity; ++a) fact.args.push_back(encode(t[a]));
                }
                facts->push_back(std::move(fact));
            }
        }
        sort_by_fluent(facts);
        facts->erase(std::unique(facts->begin(), facts->end()), facts->end());
        return true;
    }

    /// A world's facts and its members' signatures (member_signatures).
    struct Seen {
        std::uint64_t node = 0;  // the node's id
        std::vector<Fact> facts;
        Signatures signatures;
    };

    /// n's facts and signatures.  A search asks for the same world's
    /// twice in a row (visit/3 to tell whether it is new, then sweep/9 to
    /// expand it): the last one is kept.  Null with an
    /// exception pending when the world cannot be computed.
    const Seen* seen_world(Node* n) {
        if (seen_.node == n->id && n->id != 0) return &seen_;
        seen_.node = 0;
        seen_.facts.clear();
        if (!world(n, &seen_.facts)) return nullptr;
        member_signatures(seen_.facts, &seen_.signatures);
        seen_.node = n->id;
        return &seen_;
    }

    /// A class member (its rank in the class) and its signature in a world.
    struct Ranked {
        std::size_t hash;  // the signature's
        Signatures::Span signature;
        std::uint32_t member;
    };

    /// Orders a class's members by signature, then rank: by the
    /// signatures' hashes, which sorts integers rather than walking facts
    /// (at 60 blocks, 46 members of a class share one signature), and
    /// lexicographically in the rare world where two different signatures
    /// of the class share a hash.  Either order is a function of the
    /// world's signatures alone, which renaming members leaves as they are,
    /// so symmetric worlds take the same one.
    static void order_by_signature(std::vector<Ranked>* order) {
        std::sort(order->begin(), order->end(), [](const Ranked& x, const Ranked& y) {
            return x.hash != y.hash ? x.hash < y.hash : x.member < y.member;
        });
        for (std::size_t i = 1; i < order->size(); ++i) {
            const Ranked& x = (*order)[i - 1];
            const Ranked& y = (*order)[i];
            if (x.hash == y.hash && x.signature != y.signature) {
                std::sort(order->begin(), order->end(), [](const Ranked& a, const Ranked& b) {
                    if (a.signature != b.signature) return a.signature < b.signature;
                    return a.member < b.member;
                });
                internal::note_signature_collision();
                return;
            }
        }
    }

    /// Renames class members by their signatures in this world, and
    /// leaves out the facts of the members no fact of which names another
    /// member (alone: the bench's clear blocks on the table), which
    /// summary_ stands for instead: per class, each run of alone members
    /// of one signature, by its place in the order, its length and the
    /// signature.  The facts and the summary are equal for two worlds
    /// exactly when the renamed facts are: a member's signature is read off
    /// the renamed facts it is in, and the alone members' facts off their
    /// signatures; the ranks follow from the signatures' order.  A world
    /// of 60 blocks has some 190 facts, 92 of them of its 46 clear blocks.
    void canonicalize(const Signatures& signatures, std::vector<Fact>* facts) {
        summary_.clear();
        if (classes_.empty()) return;
        // new index of each member within its class: renamed_[c][r]
        renamed_.resize(classes_.size());
        alone_.resize(classes_.size());
        for (std::uint32_t c = 0; c < classes_.size(); ++c) {
            order_.clear();
            signatures.of_class(class_first_, c, &spans_);
            for (std::uint32_t r = 0; r < classes_[c].size(); ++r)
                order_.push_back({hashes_collide_ ? 0 : spans_[r].hash(), spans_[r], r});
            order_by_signature(&order_);
            renamed_[c].resize(order_.size());
            for (std::uint32_t i = 0; i < order_.size(); ++i) renamed_[c][order_[i].member] = i;
            alone_[c].assign(order_.size(), 0);
            for (std::size_t i = 0; i < order_.size();) {
                const Signatures::Span& sig = order_[i].signature;
                std::size_t j = i + 1;
                while (j < order_.size() && order_[j].signature == sig) ++j;
                if (sig.alone()) {
                    for (std::size_t k = i; k < j; ++k) alone_[c][order_[k].member] = 1;
                    summary_.insert(summary_.end(), {c, i, j - i, static_cast<std::uint64_t>(sig.last - sig.first)});
                    for (const Signatures::Entry* e = sig.first; e != sig.last; ++e) {
                        summary_.push_back(e->fact.fluent);
                        for (const Code& code : e->fact.args) summary_.insert(summary_.end(), {code.kind, code.payload});
                    }
                }
                i = j;
            }
        }
        std::size_t kept = 0;
        for (std::size_t i = 0; i < facts->size(); ++i) {
            Fact& f = (*facts)[i];
            bool names_alone = false;
            for (Code& c : f.args)
                if (c.kind == Code::Member) {
                    const auto cls = static_cast<std::uint32_t>(c.payload >> 32);
                    const auto r = static_cast<std::uint32_t>(c.payload & 0xffffffffULL);
                    names_alone = names_alone || alone_.at(cls).at(r) != 0;
                    c.payload = (std::uint64_t{cls} << 32) | renamed_.at(cls).at(r);
                }
            if (names_alone) continue;
            if (kept != i) (*facts)[kept] = std::move(f);
            ++kept;
        }
        facts->erase(facts->begin() + static_cast<std::ptrdiff_t>(kept), facts->end());
        sort_by_fluent(facts);
    }

    // Buffers kept from world to world (identifying one allocated several).
    std::vector<const AtomList*> lists_;
    std::vector<Fact> canonical_;
    std::vector<Ranked> order_;
    std::vector<std::vector<std::uint32_t>> renamed_;
    std::vector<std::uint64_t> flat_;
    std::vector<Signatures::Span> spans_;
    std::vector<std::vector<std::uint8_t>> alone_;  // by class and member: alone (canonicalize)
    std::vector<std::uint64_t> summary_;             // the alone members' runs (canonicalize)

    Seen seen_;
    std::uint64_t sweep_node_ = 0;  // the node sweep_ranks_ are the candidates of
    ActionTable::Ranks sweep_ranks_;
    std::vector<std::vector<atom_t>> classes_;
    bool hashes_collide_;  // SignatureHashesCollide, when the search began
    std::unordered_map<atom_t, std::pair<std::uint32_t, std::uint32_t>> member_of_;
    std::vector<std::size_t> class_first_;  // by class: its first member's place among all members; then their number
    std::unordered_map<std::string, std::uint64_t> compounds_;
    /// The number of a world (its facts, canonical, and canonicalize's
    /// summary of the rest), new or met before.
    std::uint32_t world_number(const std::vector<Fact>& facts) {
        std::vector<std::uint64_t>& flat = flat_;
        flat.clear();
        std::size_t h = 1469598103934665603ULL;
        flat.push_back(summary_.size());
        flat.insert(flat.end(), summary_.begin(), summary_.end());
        for (const Fact& f : facts) {
            flat.push_back(0xffffffff00000000ULL | f.fluent);
            for (const Code& c : f.args) {
                flat.push_back(c.kind);
                flat.push_back(c.payload);
            }
        }
        for (std::uint64_t w : flat) h = internal::combine(h, w);
        auto& bucket = worlds_[h];
        for (const auto& [other, id] : bucket)
            if (other == flat) return id;
        const auto id = static_cast<std::uint32_t>(met_unkeyed_.size());
        bucket.emplace_back(flat, id);
        met_unkeyed_.push_back(false);
        return id;
    }

    std::unordered_map<std::size_t, std::vector<std::pair<std::vector<std::uint64_t>, std::uint32_t>>> worlds_;
    std::vector<bool> met_unkeyed_;          // by world number: met by an unkeyed visit
    std::unordered_set<std::string> keyed_;  // key, '\0', world number
    std::size_t ticks_ = 0;
    std::shared_ptr<const ActionTable> actions_;
    SearchProgress::Search kind_;
    std::chrono::steady_clock::time_point began_;
    std::chrono::steady_clock::time_point reported_;
    std::size_t depth_ = 0;
    std::vector<Expanded> expanded_;
    std::vector<Entry> level_, next_level_;
    static constexpr std::uint32_t kUnnumbered = 0xffffffffU;
    std::vector<std::uint32_t> number_of_rank_;                      // by rank: the action's number, or kUnnumbered
    std::vector<record_t> level_actions_;                            // by action number
    std::unordered_map<std::string, std::uint32_t> action_numbers_;  // an action's external record -> its number

    void report_progress() {
        const auto now = std::chrono::steady_clock::now();
        if (now - began_ < std::chrono::seconds(1) || now - reported_ < std::chrono::seconds(1)) return;
        reported_ = now;
        try {  // a progress report never breaks the search
            (*progress_sink)(SearchProgress{kind_, ticks_, depth_, std::chrono::duration<double>(now - began_).count()});
        } catch (...) {
        }
    }
};

struct Searches {
    std::mutex mutex;
    std::unordered_map<std::int64_t, std::unique_ptr<SearchTable>> open;
    std::int64_t next = 1;
};

}  // namespace

ProgressScope::ProgressScope(std::function<void(const SearchProgress&)> sink)
    : sink_(std::move(sink)), previous_(progress_sink) {
    progress_sink = &sink_;
}

ProgressScope::~ProgressScope() { progress_sink = previous_; }

SignatureHashesCollide::SignatureHashesCollide() : previous_(signature_hashes_collide) {
    signature_hashes_collide = true;
}

SignatureHashesCollide::~SignatureHashesCollide() { signature_hashes_collide = previous_; }

namespace {

Searches& searches() {
    static Searches s;
    return s;
}

SearchTable* table(term_t handle) {
    int64_t id = 0;
    if (!PL_get_int64(handle, &id)) return nullptr;
    std::lock_guard<std::mutex> lock(searches().mutex);
    const auto found = searches().open.find(id);
    return found == searches().open.end() ? nullptr : found->second.get();
}

/// golem_native_search_begin(+Kind, +Classes, -Search): Kind is recovery,
/// lookahead or verify; Classes is a list of lists of atoms
/// (interchangeable objects).
foreign_t pl_search_begin(term_t kind_term, term_t classes, term_t search) {
    internal::taint_check();
    char* kind_name = nullptr;
    if (!PL_get_atom_chars(kind_term, &kind_name)) return internal::raise("a search kind is an atom");
    const std::string name = kind_name;
    const auto kind = name == "lookahead" ? SearchProgress::Search::Lookahead
                      : name == "verify"  ? SearchProgress::Search::Verify
                                          : SearchProgress::Search::Recovery;
    std::vector<std::vector<atom_t>> parsed;
    term_t tail = PL_copy_term_ref(classes);
    term_t head = PL_new_term_ref();
    term_t inner = PL_new_term_ref();
    term_t member = PL_new_term_ref();
    while (PL_get_list(tail, head, tail)) {
        std::vector<atom_t> cls;
        if (!PL_put_term(inner, head)) return FALSE;
        while (PL_get_list(inner, member, inner)) {
            atom_t a = 0;
            if (!PL_get_atom(member, &a)) return internal::raise("symmetry classes are lists of atoms");
            cls.push_back(a);
        }
        if (cls.size() >= 2) parsed.push_back(std::move(cls));
    }
    std::int64_t id = 0;
    {
        std::lock_guard<std::mutex> lock(searches().mutex);
        id = searches().next++;
        searches().open.emplace(id, std::make_unique<SearchTable>(kind, std::move(parsed)));
    }
    return PL_unify_int64(search, id);
}

}  // namespace

bool action_answers_shelf(term_t search, std::shared_ptr<ActionAnswersShelf>* shelf) {
    const SearchTable* t = table(search);
    if (t == nullptr) return internal::raise("no such search");
    *shelf = t->action_answers();
    return true;
}

namespace {

/// The search a handle names, and the node a situation term names: false
/// with an exception pending when either is not what it should be.
bool search_and_node(term_t search, term_t node, SearchTable** t, Node** n) {
    *t = table(search);
    if (*t == nullptr) return internal::raise("no such search");
    return internal::get_node(node, n) || internal::raise("not a native situation");
}

/// The search a handle names and a domain's module: false with an
/// exception pending when either is not what it should be.
bool search_and_domain(term_t search, term_t domain, SearchTable** t, atom_t* module) {
    *t = table(search);
    if (*t == nullptr) return internal::raise("no such search");
    return PL_get_atom(domain, module) || internal::raise("a domain is a module name");
}

foreign_t visit(term_t search, term_t node, const std::string& key, term_t fresh) {
    internal::taint_check();
    SearchTable* t = nullptr;
    Node* n = nullptr;
    bool is_new = false;
    if (!search_and_node(search, node, &t, &n) || !t->visit(n, key, &is_new)) return FALSE;
    return PL_unify_atom_chars(fresh, is_new ? "true" : "false");
}

/// golem_native_search_visit(+Search, +Node, -New): New is true when the
/// world of Node is new to the search (and it is noted), false otherwise.
foreign_t pl_search_visit(term_t search, term_t node, term_t fresh) { return visit(search, node, {}, fresh); }

/// golem_native_search_visit_keyed(+Search, +Node, +Key, -New): as
/// golem_native_search_visit, for the pair of Key (text) and Node's world.
foreign_t pl_search_visit_keyed(term_t search, term_t node, term_t key, term_t fresh) {
    char* text = nullptr;
    size_t len = 0;
    if (!PL_get_nchars(key, &len, &text, CVT_ATOM | CVT_STRING | BUF_STACK | REP_UTF8))
        return internal::raise("search keys are text");
    return visit(search, node, std::string(text, len), fresh);
}

/// golem_native_search_cached_actions(+Search, +Domain): semidet; the
/// search uses the actions an earlier search of Domain with the same
/// classes was given.
foreign_t pl_search_cached_actions(term_t search, term_t domain) {
    internal::taint_check();
    SearchTable* t = nullptr;
    atom_t module = 0;
    return search_and_domain(search, domain, &t, &module) && t->use_cached_actions(module);
}

/// golem_native_search_actions(+Search, +Domain, +Actions): the ground
/// primitive actions of Domain, in declaration order.
foreign_t pl_search_actions(term_t search, term_t domain, term_t actions) {
    internal::taint_check();
    SearchTable* t = nullptr;
    atom_t module = 0;
    if (!search_and_domain(search, domain, &t, &module)) return FALSE;
    return t->set_actions(module, actions) || internal::raise("search actions must be ground");
}

/// golem_native_search_sweep(+Search, +Memo, +Node, +Expanded, +Keep,
/// +Budgets, +From, +FromPossible, -Stop): SearchTable::sweep over
/// Node's candidate actions from index From (FromPossible: true when the
/// action at From is known possible, unknown otherwise), Node being
/// expanded world Expanded; Keep is next_level or last_level, Budgets
/// limits(Nodes, Seconds, Start).  Stop is done, nodes or seconds (a
/// budget), possible(I, Rank, Action) or check(I, Action).
foreign_t pl_search_sweep(term_t search, term_t memo_handle, term_t node, term_t expanded, term_t keep,
                          term_t budgets, term_t from, term_t from_possible, term_t stop) {
    internal::taint_check();
    SearchTable* t = nullptr;
    Node* n = nullptr;
    if (!search_and_node(search, node, &t, &n)) return FALSE;
    CheckMemo* memo = find_check_memo(memo_handle);
    if (memo == nullptr) return internal::raise("no such memo of checks");
    int64_t x = 0;
    int64_t first = 0;
    char* keep_text = nullptr;
    char* possible_text = nullptr;
    term_t arg = PL_new_term_ref();
    int64_t nodes = 0;
    SearchTable::Budgets limits{0, 0, 0};
    if (!PL_get_int64(expanded, &x) || !PL_get_int64(from, &first) || first < 0 ||
        !PL_get_atom_chars(keep, &keep_text) || !PL_get_atom_chars(from_possible, &possible_text) ||
        !PL_get_arg(1, budgets, arg) || !PL_get_int64(arg, &nodes) || nodes < 0 || !PL_get_arg(2, budgets, arg) ||
        !PL_get_float(arg, &limits.seconds) || !PL_get_arg(3, budgets, arg) || !PL_get_float(arg, &limits.start))
        return internal::raise("not a sweep of a search's world");
    limits.nodes = static_cast<std::size_t>(nodes);
    SearchTable::SweepStop result;
    term_t action = PL_new_term_ref();
    if (!t->sweep(n, *memo, x, std::string(keep_text) == "last_level", limits, static_cast<std::size_t>(first),
                  std::string(possible_text) == "true", &result, action))
        return FALSE;
    using Kind = SearchTable::SweepStop::Kind;
    switch (result.kind) {
        case Kind::done: return PL_unify_atom_chars(stop, "done");
        case Kind::nodes: return PL_unify_atom_chars(stop, "nodes");
        case Kind::seconds: return PL_unify_atom_chars(stop, "seconds");
        case Kind::ask_possible:
            return PL_unify_term(stop, PL_FUNCTOR_CHARS, "possible", 3, PL_INT64, static_cast<int64_t>(result.index),
                                 PL_INT64, static_cast<int64_t>(result.rank), PL_TERM, action);
        case Kind::check:
            return PL_unify_term(stop, PL_FUNCTOR_CHARS, "check", 2, PL_INT64, static_cast<int64_t>(result.index),
                                 PL_TERM, action);
    }
    return FALSE;
}

/// golem_native_search_expanded(+Search, +Node, +Parent, +ActionNumber,
/// -Expanded): notes Node's situation as expanded, reached from expanded
/// world Parent (-1: the root) by the action numbered ActionNumber.
foreign_t pl_search_expanded(term_t search, term_t node, term_t parent, term_t action_number, term_t expanded) {
    internal::taint_check();
    SearchTable* t = nullptr;
    Node* n = nullptr;
    int64_t from = 0;
    int64_t number = 0;
    if (!search_and_node(search, node, &t, &n)) return FALSE;
    if (!PL_get_int64(parent, &from) || !PL_get_int64(action_number, &number) || number < 0)
        return internal::raise("an expanded world's parent and action are numbers");
    const std::int64_t x = t->add_expanded(n, from, static_cast<std::uint32_t>(number));
    if (x < 0) return internal::raise("no such expanded world");
    return PL_unify_int64(expanded, x);
}

/// The search a handle names and an integer argument of one of its
/// levels' predicates: false with an exception pending when either is
/// not what it should be.
bool search_and_number(term_t search, term_t number, SearchTable** t, int64_t* n) {
    internal::taint_check();
    *t = table(search);
    if (*t == nullptr) return internal::raise("no such search");
    return PL_get_int64(number, n) || internal::raise("a search level's worlds and entries are numbered");
}

/// golem_native_search_keep(+Search, +Expanded, +Action): the world Action
/// leads to from expanded world Expanded is an entry of the next level.
foreign_t pl_search_keep(term_t search, term_t expanded, term_t action) {
    SearchTable* t = nullptr;
    int64_t x = 0;
    return search_and_number(search, expanded, &t, &x) && t->add_entry(x, action);
}

/// golem_native_search_level(+Search, -Count): the next level becomes the
/// current one; Count is how many entries it has.
foreign_t pl_search_level(term_t search, term_t count) {
    internal::taint_check();
    SearchTable* t = table(search);
    if (t == nullptr) return internal::raise("no such search");
    return PL_unify_int64(count, static_cast<int64_t>(t->start_level()));
}

/// golem_native_search_entry(+Search, +I, -Expanded, -ParentNode,
/// -ActionNumber, -Action): entry I (from 0) of the current level.
foreign_t pl_search_entry(term_t search, term_t index, term_t expanded, term_t parent_node, term_t action_number,
                          term_t action) {
    SearchTable* t = nullptr;
    int64_t i = 0;
    if (!search_and_number(search, index, &t, &i)) return FALSE;
    return (i >= 0 || internal::raise("no such entry of the level")) &&
           t->entry(static_cast<std::size_t>(i), expanded, parent_node, action_number, action);
}

/// golem_native_search_plan(+Search, +Expanded, -Actions): the actions
/// from the root to expanded world Expanded, first first.
foreign_t pl_search_plan(term_t search, term_t expanded, term_t actions) {
    SearchTable* t = nullptr;
    int64_t x = 0;
    return search_and_number(search, expanded, &t, &x) && t->plan(x, actions);
}

/// golem_native_search_tick(+Search, -Count): counts one thing examined
/// (the node budget of either search: golem_search_table); Count is how
/// many so far.
foreign_t pl_search_tick(term_t search, term_t count) {
    internal::taint_check();
    SearchTable* t = table(search);
    if (t == nullptr) return internal::raise("no such search");
    return PL_unify_int64(count, static_cast<int64_t>(t->tick()));
}

/// golem_native_search_depth(+Search, +Depth): the search now tries
/// plans of length Depth (for its progress reports).
foreign_t pl_search_depth(term_t search, term_t depth) {
    internal::taint_check();
    SearchTable* t = table(search);
    int64_t d = 0;
    if (t == nullptr || !PL_get_int64(depth, &d)) return internal::raise("no such search or depth");
    t->set_depth(static_cast<std::size_t>(d));
    return TRUE;
}

/// golem_native_search_end(+Search): forgets the search.
foreign_t pl_search_end(term_t search) {
    internal::taint_check();
    int64_t id = 0;
    if (!PL_get_int64(search, &id)) return FALSE;
    std::unique_ptr<SearchTable> gone;
    {
        std::lock_guard<std::mutex> lock(searches().mutex);
        const auto found = searches().open.find(id);
        if (found == searches().open.end()) return TRUE;
        gone = std::move(found->second);
        searches().open.erase(found);
    }
    return TRUE;
}

}  // namespace

void register_predicates_of_search() {
    struct Foreign {
        const char* name;
        int arity;
        pl_function_t function;
    };
    static const Foreign predicates[] = {
        {"golem_native_search_begin", 3, reinterpret_cast<pl_function_t>(pl_search_begin)},
        {"golem_native_search_depth", 2, reinterpret_cast<pl_function_t>(pl_search_depth)},
        {"golem_native_search_visit", 3, reinterpret_cast<pl_function_t>(pl_search_visit)},
        {"golem_native_search_visit_keyed", 4, reinterpret_cast<pl_function_t>(pl_search_visit_keyed)},
        {"golem_native_search_cached_actions", 2, reinterpret_cast<pl_function_t>(pl_search_cached_actions)},
        {"golem_native_search_actions", 3, reinterpret_cast<pl_function_t>(pl_search_actions)},
        {"golem_native_search_expanded", 5, reinterpret_cast<pl_function_t>(pl_search_expanded)},
        {"golem_native_search_sweep", 9, reinterpret_cast<pl_function_t>(pl_search_sweep)},
        {"golem_native_search_keep", 3, reinterpret_cast<pl_function_t>(pl_search_keep)},
        {"golem_native_search_level", 2, reinterpret_cast<pl_function_t>(pl_search_level)},
        {"golem_native_search_entry", 6, reinterpret_cast<pl_function_t>(pl_search_entry)},
        {"golem_native_search_plan", 3, reinterpret_cast<pl_function_t>(pl_search_plan)},
        {"golem_native_search_tick", 2, reinterpret_cast<pl_function_t>(pl_search_tick)},
        {"golem_native_search_end", 1, reinterpret_cast<pl_function_t>(pl_search_end)},
    };
    for (const Foreign& p : predicates)
        PL_register_foreign_in_module("golem_native", p.name, p.arity, p.function, 0);
}

}  // namespace golem::native
