// Internal: the native store's data structures, shared by store.cpp (the
// situations and their fluent atoms) and search.cpp (canonical world
// states for search).
#pragma once

#include <SWI-Prolog.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace golem::native::internal {

// ---------------------------------------------------------------------------
// Values and atom lists

/// One argument of a ground fluent atom.
struct Value {
    enum class Kind : std::uint8_t { Atom, Integer, Compound };
    Kind kind = Kind::Atom;
    std::uintptr_t word = 0;  // atom_t or int64 bits
    std::shared_ptr<const std::string> text;  // Compound: canonical writeq text
    record_t record = nullptr;                // Compound: for unification

    bool operator==(const Value& o) const {
        if (kind != o.kind) return false;
        if (kind == Kind::Compound) return *text == *o.text;
        return word == o.word;
    }
    std::size_t hash() const {
        if (kind == Kind::Compound) return std::hash<std::string>()(*text) ^ 0x9e3779b97f4a7c15ULL;
        return std::hash<std::uintptr_t>()(word) * 31u + static_cast<std::size_t>(kind);
    }
};

inline std::size_t combine(std::size_t h, std::size_t v) { return h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2)); }

/// The true atoms of one fluent at a node, in the axioms' order (with
/// repetitions, as the axioms give them), and a set for ground lookups.
class AtomList {
public:
    AtomList(std::size_t arity, std::vector<Value> values) : arity_(arity), values_(std::move(values)) {
        hash_ = hash_of(arity_, values_, 0);
        const std::size_t n = count();
        if (n == 0) return;
        std::size_t size = 4;
        while (size < 2 * n) size <<= 1;
        slots_.assign(size, 0);
        mask_ = size - 1;
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t j = slot_of(&values_[i * arity_]);
            while (slots_[j] != 0) j = (j + 1) & mask_;
            slots_[j] = static_cast<std::uint32_t>(i + 1);
        }
    }
    ~AtomList() {
        for (auto& v : values_) {
            if (v.kind == Value::Kind::Atom) PL_unregister_atom(static_cast<atom_t>(v.word));
            if (v.kind == Value::Kind::Compound) PL_erase(v.record);
        }
    }
    AtomList(const AtomList&) = delete;
    AtomList& operator=(const AtomList&) = delete;

    std::size_t arity() const { return arity_; }
    std::size_t count() const { return arity_ == 0 ? (values_.empty() ? zero_arity_count_ : 0) : values_.size() / arity_; }
    const Value* tuple(std::size_t i) const { return &values_[i * arity_]; }
    std::size_t hash() const { return hash_; }
    const std::vector<Value>& values() const { return values_; }
    std::size_t zero_arity_count() const { return zero_arity_count_; }

    /// Whether the ground tuple is in the list.
    bool contains(const Value* tuple) const {
        if (slots_.empty()) return false;
        for (std::size_t j = slot_of(tuple); slots_[j] != 0; j = (j + 1) & mask_)
            if (std::equal(tuple, tuple + arity_, this->tuple(slots_[j] - 1))) return true;
        return false;
    }

    void set_zero_arity_count(std::size_t n) { zero_arity_count_ = n; hash_ = hash_of(arity_, values_, n); }

    /// The hash() of a list of these atoms (zero_arity_count: how often a
    /// fluent without arguments holds), without making the list.
    static std::size_t hash_of(std::size_t arity, const std::vector<Value>& values, std::size_t zero_arity_count) {
        std::size_t h = combine(arity, arity == 0 ? 0 : values.size() / arity);
        for (const auto& v : values) h = combine(h, v.hash());
        return arity == 0 && zero_arity_count != 0 ? combine(h, zero_arity_count) : h;
    }
    /// Whether the list has exactly these atoms.
    bool same_as(std::size_t arity, const std::vector<Value>& values, std::size_t zero_arity_count) const {
        return arity_ == arity && values_ == values && (arity != 0 || zero_arity_count_ == zero_arity_count);
    }

private:
    /// Where a tuple's search starts in slots_: its hash, mixed (an atom's
    /// handle has constant low bits, which the mask would keep).
    std::size_t slot_of(const Value* t) const {
        std::uint64_t h = 17;
        for (std::size_t a = 0; a < arity_; ++a) h = combine(h, t[a].hash());
        h ^= h >> 33;
        h *= 0xff51afd7ed558ccdULL;
        h ^= h >> 33;
        return static_cast<std::size_t>(h) & mask_;
    }
    std::size_t arity_;
    std::vector<Value> values_;
    std::size_t zero_arity_count_ = 0;  // for fluents without arguments: how often they hold
    std::size_t hash_ = 0;
    // An open-addressing set of the tuples: 1 + the tuple's number, or 0
    // for an empty slot, at most half of them full.  One allocation per
    // list (a hash map allocated a node per tuple, and lists are made by
    // the thousand), and one probe for most lookups (a sorted array of
    // hashes took a binary search).
    std::vector<std::uint32_t> slots_;
    std::size_t mask_ = 0;
};

using ListPtr = std::shared_ptr<const AtomList>;

// ---------------------------------------------------------------------------
// Nodes

struct DomainStore;

/// A situation: the root s0 of a domain, or do(action, parent).
struct Node {
    DomainStore* domain = nullptr;
    Node* parent = nullptr;          // retained
    record_t action = nullptr;       // null at the root
    std::uint64_t id = 0;
    std::size_t depth = 0;
    std::atomic<long> refs{0};       // the blob, children, and the root's domain
    /// Per fluent, its atoms, computed on first use and then never
    /// changed: read without a lock (an atomic shared_ptr takes one).
    std::unique_ptr<std::atomic<const AtomList*>[]> lists;
    std::unique_ptr<ListPtr[]> owners;  // keep lists alive; written once, by the thread that set lists[f]
    std::atomic<std::uint32_t> probes{0};  // ground atoms answered by their axioms alone (ground_holds)
};

/// A test A \= P of an axiom's frame (prolog/golem/frame_axioms.pl): P's
/// name and, per argument, the fluent's argument it is, a variable of P
/// alone, or a constant.
struct FrameGuard {
    struct Argument {
        enum class Kind : std::uint8_t { Head, Fresh, Constant };
        Kind kind = Kind::Constant;
        std::uint32_t index = 0;  // Head: the fluent's argument; Fresh: P's variable
        Value constant;           // an atom (registered) or an integer
    };
    atom_t name = 0;
    std::vector<Argument> arguments;
};

/// One path of a frame's effects, given without Prolog
/// (golem_frame_axioms:effect_rules/3): the action unifies with a
/// pattern, then each literal is a primitive fluent asked of the
/// situation before it, and then the head is a solution.
struct EffectRule {
    struct Argument {
        bool variable = false;
        std::uint32_t index = 0;  // a variable's number, from 0
        Value constant;           // an atom (registered) or an integer
    };
    struct Literal {
        std::uint32_t fluent = 0;
        std::vector<Argument> arguments;
    };
    atom_t action = 0;
    std::vector<Argument> action_arguments;
    std::vector<Literal> literals;
    std::vector<Argument> head;
    /// The most variables a rule may have.
    static constexpr std::size_t kMostVariables = 32;
};

/// The frame of a fluent's successor-state axiom: at do(A, S), the atoms
/// of S that no guard rules out, after the solutions of `effects` (the
/// axiom's other clauses and disjuncts; null when there are none).
struct FrameAxiom {
    predicate_t effects = nullptr;
    /// When set, the effects' paths, which the store follows in C++
    /// instead of running `effects` (native_effects in store.cpp).
    std::optional<std::vector<EffectRule>> rules;
    std::vector<FrameGuard> guards;
    /// The names and arities of the actions for which the effects can have
    /// a solution (golem_frame_axioms:effect_actions/2); unset: any action.
    std::optional<std::vector<std::pair<atom_t, std::size_t>>> effect_actions;
    bool may_have_effects(atom_t name, std::size_t arity) const {
        return effects != nullptr &&
               (!effect_actions || std::find(effect_actions->begin(), effect_actions->end(),
                                             std::make_pair(name, arity)) != effect_actions->end());
    }
};

struct DomainStore {
    atom_t module = 0;
    std::vector<functor_t> fluents;  // F/N without the situation
    std::vector<predicate_t> axioms;  // F/N+1, the fluent with its situation, in the domain's module
    std::vector<std::optional<FrameAxiom>> frames;  // per fluent, when its axiom ends in a frame
    std::unordered_map<functor_t, std::size_t> index;
    Node* root = nullptr;
};

// ---------------------------------------------------------------------------
// What a check reads of its world (check_memo.cpp)

/// The most arguments a fluent may have in the native store.
constexpr std::size_t kMaxFluentArity = 16;

/// One question a check asked of the world it started from, a fluent
/// with some arguments bound, and the answer: the matching atoms in the
/// axioms' order.
struct Read {
    std::uint32_t fluent = 0;
    std::vector<std::uint8_t> bound;  // per argument: 1 when bound
    std::vector<Value> values;        // the bound arguments, in order
    std::size_t count = 0;            // atoms that matched
    std::vector<Value> answer;        // their unbound arguments, flattened

    bool same_question(const Read& o) const {
        return fluent == o.fluent && bound == o.bound && values == o.values;
    }
    bool same_answer(const Read& o) const { return count == o.count && answer == o.answer; }
};

/// The question `pattern` (arity arguments, bound[a] when bound) asks of
/// fluent `fluent` with atoms `list`, answered.
Read read_of(const AtomList& list, std::uint32_t fluent, std::size_t arity, const Value* query, const bool* bound);
/// The question whether the ground atom `query` of fluent `fluent`
/// holds, answered.
Read ground_read(std::uint32_t fluent, std::size_t arity, const Value* query, bool holds);

/// While a check runs (a deterministic Prolog run from one situation,
/// such as "does the rest of the program terminate from here?"), what it
/// reads of that situation's world.  Questions asked of situations the
/// check reached from it are not noted: their atoms follow from what it
/// read of the world.  Anything else a check might depend on (a parent,
/// a history, a search table) taints the recording.
struct CheckRecording {
    Node* root = nullptr;
    std::unordered_set<const Node*> reached;  // situations the check made from root
    std::vector<const Node*> filling;         // nodes whose atoms are being computed, innermost last
    std::vector<Read> reads;
    bool tainted = false;
};

/// The recording of the check running on this thread, if any.
CheckRecording*& check_recording();

/// Notes that the check in progress, if any, used the store otherwise
/// than by asking its world's atoms and making successors (a check that
/// searches, or reads a history, depends on more than its world).
inline void taint_check() {
    if (CheckRecording* r = check_recording()) r->tainted = true;
}

/// A node from a term holding its blob; false when it is not one.
bool get_node(term_t t, Node** n);
/// Unifies t with n's blob.
bool unify_node(term_t t, Node* n);
/// Whether every fluent's atoms at n are known.
bool complete(const Node* n);
/// Fluent f's atoms at n, computed if need be (null: failure or a
/// pending Prolog exception); they live as long as n.
const AtomList* list_at(Node* n, std::size_t f);
/// Whether the ground atom `query` (arity arguments) of fluent f holds at
/// n, computing what is needed (empty: a pending Prolog exception).
std::optional<bool> ground_holds(Node* n, std::size_t f, const Value* query);
/// Whether a ground atom `query` of fluent f at do(A, parent), a situation
/// not made, may be answered by the fluent's axioms for that atom alone:
/// the parent's atoms are all known, no check is being recorded, and the
/// atom's arguments are atoms or numbers.
bool may_probe_after(const Node* parent, std::size_t f, const Value* query);
/// Whether the ground atom `query` of fluent f holds at do(action,
/// parent), a situation not made: answered by the fluent's axioms for
/// that atom alone, as ground_holds would answer it for the made
/// situation, within the same number of such answers (*probes counts
/// them).  Empty when it cannot be answered so (the parent's atoms not
/// all known, a compound argument, a check being recorded, the count
/// reached) or with a pending Prolog exception.
/// With `reads`, what the axioms read of the parent is recorded there
/// (a CheckRecording whose root is the parent: *tainted when they used
/// the store otherwise).
std::optional<bool> ground_holds_after(Node* parent, term_t action, std::size_t f, const Value* query,
                                      std::uint32_t* probes, std::vector<Read>* reads = nullptr,
                                      bool* tainted = nullptr);
/// Fluent f's atoms at do(action, parent), a situation not made (null
/// when the parent's atoms are not all known, a check is being recorded,
/// or with a pending Prolog exception).
ListPtr list_after(Node* parent, term_t action, std::size_t f);
/// Counts a world the memo of failed checks failed without its situation
/// being made (NativeStoreStatistics::unmade_failures).
void note_unmade_failure();
/// Counts a class of a world whose members were ordered by comparing
/// their signatures, two different ones sharing a hash
/// (NativeStoreStatistics::signature_collisions).
void note_signature_collision();
/// Counts a ground atom of a situation not made that a probe tree
/// answered (NativeStoreStatistics::remembered_atoms).
void note_remembered_atom();
/// Adds a reference to n / drops one.
void retain(Node* n);
void release(Node* n);
/// Raises error(golem_error(native, Message), _) in Prolog.
foreign_t raise(const std::string& message);
/// Converts a ground argument; false when it is not ground.
bool to_value(term_t arg, Value* v);

}  // namespace golem::native::internal
