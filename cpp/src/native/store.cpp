#include "native/store.hpp"
#include "native/store_internal.hpp"
#include "sanitized_build.hpp"

#include <SWI-Stream.h>
#include <SWI-Prolog.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <memory>
#include <mutex>
#include <new>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>


namespace golem::native {
namespace internal {

struct Store {
    std::mutex mutex;  // guards everything below
    std::unordered_map<atom_t, std::unique_ptr<DomainStore>> domains;
    std::unordered_multimap<std::size_t, std::weak_ptr<const AtomList>> lists;
    std::size_t lists_after_sweep = 0;  // lists' size when its dead entries were last swept
    std::vector<Node*> released;  // nodes whose last reference went away
    std::atomic<std::uint64_t> next_id{1};
    std::atomic<std::size_t> live_nodes{0};
    std::atomic<std::size_t> created_nodes{0};
    std::atomic<std::size_t> computed_lists{0};
    std::atomic<std::size_t> probed_atoms{0};
    std::atomic<std::size_t> unmade_failures{0};
    std::atomic<std::size_t> signature_collisions{0};
    std::atomic<std::size_t> remembered_atoms{0};
    std::atomic<std::size_t> framed_lists{0};
};

/// The store is never destroyed.  Prolog's gc thread releases situation
/// blobs (release() below) whenever it collects atoms, up to the process's
/// very end, also after main() has returned and static objects are being
/// destroyed: a destroyed store there was a double free at the end of long
/// runs (golem verify --seconds aborted with SIGABRT after its verdict).
Store& store() {
    alignas(Store) static unsigned char storage[sizeof(Store)];
    static Store* const s = ::new (storage) Store;  // placement: nothing owns it, so nothing destroys it
    return *s;
}

void retain(Node* n) { n->refs.fetch_add(1, std::memory_order_relaxed); }

/// Drops a reference.  Nodes are not freed here (this may run inside
/// Prolog's atom garbage collector, where Prolog must not be called);
/// they are queued and freed by reclaim().
void release(Node* n) {
    if (n->refs.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard<std::mutex> lock(store().mutex);
        store().released.push_back(n);
    }
}

/// Frees the nodes (and then their parents, lists and atoms) that lost
/// their last reference.  Called from foreign predicates, outside AGC.
void reclaim() {
    std::vector<Node*> batch;
    for (;;) {
        {
            std::lock_guard<std::mutex> lock(store().mutex);
            if (store().released.empty()) return;
            batch.swap(store().released);
        }
        for (Node* n : batch) {
            Node* parent = n->parent;
            if (n->action != nullptr) PL_erase(n->action);
            delete n;
            store().live_nodes.fetch_sub(1, std::memory_order_relaxed);
            if (parent != nullptr) release(parent);  // queued for the next round: no deep recursion
        }
        batch.clear();
    }
}

Node* make_node(DomainStore* domain, Node* parent, record_t action) {
    auto* n = new Node;
    n->domain = domain;
    n->parent = parent;
    n->action = action;
    n->id = store().next_id.fetch_add(1, std::memory_order_relaxed);
    n->depth = parent == nullptr ? 0 : parent->depth + 1;
    n->lists = std::make_unique<std::atomic<const AtomList*>[]>(domain->fluents.size());
    n->owners = std::make_unique<ListPtr[]>(domain->fluents.size());
    if (parent != nullptr) retain(parent);
    store().live_nodes.fetch_add(1, std::memory_order_relaxed);
    store().created_nodes.fetch_add(1, std::memory_order_relaxed);
    return n;
}

// ---------------------------------------------------------------------------
// The blob: how Prolog holds a node

int blob_release(atom_t a);
int blob_compare(atom_t a, atom_t b);
int blob_write(IOSTREAM* s, atom_t a, int flags);
void blob_acquire(atom_t a);

PL_blob_t situation_blob = {
    PL_BLOB_MAGIC,
    PL_BLOB_UNIQUE,  // one atom per node: == is node identity
    "golem_situation",
    blob_release,
    blob_compare,
    blob_write,
    blob_acquire,
    nullptr,
    nullptr,
    0,
    {nullptr},
    0,
    0,
    nullptr,
    0};

Node* blob_node(atom_t a) {
    size_t len = 0;
    PL_blob_t* type = nullptr;
    void* data = PL_blob_data(a, &len, &type);
    Node* n = nullptr;
    std::memcpy(&n, data, sizeof n);
    return n;
}

void blob_acquire(atom_t a) { retain(blob_node(a)); }
int blob_release(atom_t a) {
    release(blob_node(a));
    return TRUE;
}
int blob_compare(atom_t a, atom_t b) {
    const auto x = blob_node(a)->id, y = blob_node(b)->id;
    return x < y ? -1 : x > y ? 1 : 0;
}
int blob_write(IOSTREAM* s, atom_t a, int) {
    Sfprintf(s, "<golem_situation>(%llu)", static_cast<unsigned long long>(blob_node(a)->id));
    return TRUE;
}

// SWI-Prolog keeps blobs in its atom table, which is lock-free and not
// instrumented: ThreadSanitizer cannot see that a situation blob one thread
// makes is published safely to the others, and reports Prolog's own blob
// lookups (a memcmp of the blob's bytes) as races with the making.  In
// ThreadSanitizer builds only, golem makes and reads its blobs under one
// mutex, which it can see.
namespace {
#ifdef GOLEM_TSAN
std::mutex blob_table_mutex;
struct BlobTableGuard {
    std::lock_guard<std::mutex> lock{blob_table_mutex};
};
#else
struct BlobTableGuard {};
#endif
}  // namespace

bool get_node(term_t t, Node** n) {
    PL_blob_t* type = nullptr;
    void* data = nullptr;
    size_t len = 0;
    [[maybe_unused]] const BlobTableGuard guard;
    if (!PL_get_blob(t, &data, &len, &type) || type != &situation_blob) return false;
    std::memcpy(n, data, sizeof *n);
    return true;
}

bool unify_node(term_t t, Node* n) {
    [[maybe_unused]] const BlobTableGuard guard;
    return PL_unify_blob(t, &n, sizeof n, &situation_blob) != 0;
}

// ---------------------------------------------------------------------------
// Errors for Prolog

foreign_t raise(const std::string& message) {
    term_t ex = PL_new_term_ref();
    term_t msg = PL_new_term_ref();
    if (!PL_put_chars(msg, PL_STRING | REP_UTF8, message.size(), message.data())) return FALSE;
    if (!PL_unify_term(ex, PL_FUNCTOR_CHARS, "error", 2, PL_FUNCTOR_CHARS, "golem_error", 2, PL_ATOM,
                       PL_new_atom("native"), PL_TERM, msg, PL_VARIABLE))
        return FALSE;
    return PL_raise_exception(ex);
}

foreign_t type_error(const char* expected, term_t culprit) {
    term_t ex = PL_new_term_ref();
    if (!PL_unify_term(ex, PL_FUNCTOR_CHARS, "error", 2, PL_FUNCTOR_CHARS, "type_error", 2, PL_CHARS, expected,
                       PL_TERM, culprit, PL_VARIABLE))
        return FALSE;
    return PL_raise_exception(ex);
}

// ---------------------------------------------------------------------------
// What a check reads of its world

CheckRecording*& check_recording() {
    thread_local CheckRecording* recording = nullptr;
    return recording;
}

Read ground_read(std::uint32_t fluent, std::size_t arity, const Value* query, bool holds) {
    Read r;
    r.fluent = fluent;
    r.bound.assign(arity, 1);
    r.values.assign(query, query + arity);
    r.count = holds ? 1 : 0;
    return r;
}

Read read_of(const AtomList& list, std::uint32_t fluent, std::size_t arity, const Value* query, const bool* bound) {
    if (arity > 0 && std::all_of(bound, bound + arity, [](bool b) { return b; }))
        return ground_read(fluent, arity, query, list.contains(query));
    Read r;
    r.fluent = fluent;
    if (arity == 0) {
        r.count = list.count();
        return r;
    }
    for (std::size_t a = 0; a < arity; ++a) {
        r.bound.push_back(bound[a] ? 1 : 0);
        if (bound[a]) r.values.push_back(query[a]);
    }
    for (std::size_t i = 0; i < list.count(); ++i) {
        const Value* t = list.tuple(i);
        bool match = true;
        for (std::size_t a = 0; a < arity && match; ++a) match = !bound[a] || query[a] == t[a];
        if (!match) continue;
        ++r.count;
        for (std::size_t a = 0; a < arity; ++a)
            if (!bound[a]) r.answer.push_back(t[a]);
    }
    return r;
}

/// Notes a question the recorded check asked of node n: kept when n is
/// the check's world; implied when n is a situation the check reached
/// (its atoms follow from what was read of the world) or when the world's
/// own atoms are being computed (from its parent); anything else taints.
template <typename Answer>
void note_read(CheckRecording* r, const Node* n, Answer answer) {
    if (n == r->root) {
        r->reads.push_back(answer());
    } else if (r->reached.count(n) == 0 &&
               std::find(r->filling.begin(), r->filling.end(), r->root) == r->filling.end()) {
        r->tainted = true;
    }
}

// ---------------------------------------------------------------------------
// Computing a fluent's atoms at a node

/// How deep a term may be for the store to write it as text: SWI-Prolog's
/// writer recurses on the C stack (prolog/golem/input_limits.pl,
/// max_term_depth/1, bounds what golem reads the same way).
constexpr std::size_t kMaxStoredDepth = 10000;

/// Whether t nests deeper than kMaxStoredDepth levels (list tails do not
/// count), found without recursion.
bool too_deep(term_t t) {
    static const atom_t list_cell = PL_new_atom("[|]");
    std::vector<std::pair<term_t, std::size_t>> open{{PL_copy_term_ref(t), 0}};
    while (!open.empty()) {
        auto [term, depth] = open.back();
        open.pop_back();
        if (depth > kMaxStoredDepth) return true;
        atom_t name = 0;
        size_t arity = 0;
        if (!PL_get_name_arity(term, &name, &arity)) continue;
        for (size_t i = 1; i <= arity; ++i) {
            term_t arg = PL_new_term_ref();
            _PL_get_arg(i, term, arg);
            const bool tail = arity == 2 && i == 2 && name == list_cell;
            open.emplace_back(arg, tail ? depth : depth + 1);
        }
    }
    return false;
}

/// Converts a ground argument; false when it is not ground.
bool to_value(term_t arg, Value* v) {
    atom_t a = 0;
    int64_t i = 0;
    if (PL_get_atom(arg, &a)) {
        v->kind = Value::Kind::Atom;
        v->word = a;
        return true;
    }
    if (PL_is_integer(arg) && PL_get_int64(arg, &i)) {
        v->kind = Value::Kind::Integer;
        v->word = static_cast<std::uintptr_t>(i);
        return true;
    }
    if (!PL_is_ground(arg)) return false;
    char* s = nullptr;
    size_t len = 0;
    if (!PL_get_nchars(arg, &len, &s, CVT_WRITEQ | BUF_STACK | REP_UTF8)) return false;
    v->kind = Value::Kind::Compound;
    v->text = std::make_shared<const std::string>(s, len);
    return true;
}

/// Erases the entries of lists that are gone once the table has doubled
/// since the last sweep.  A dead entry was otherwise erased only when a list
/// of its hash came again, so the table kept one for every distinct list ever
/// made: in a long run, or a process making many searches, it grew with all
/// of them instead of with the lists alive.  Amortized, one sweep step per
/// entry added.
void sweep_dead_lists(std::unordered_multimap<std::size_t, std::weak_ptr<const AtomList>>& table,
                      std::size_t& size_after_sweep) {
    constexpr std::size_t smallest_sweep = 1024;
    if (table.size() < std::max(smallest_sweep, 2 * size_after_sweep)) return;
    for (auto it = table.begin(); it != table.end();) it = it->second.expired() ? table.erase(it) : std::next(it);
    size_after_sweep = table.size();
}

/// The list alive in the table with these atoms (hash: their hash), if
/// there is one; dead entries of that hash met on the way are erased.
/// The store's mutex is held.
ListPtr interned(std::size_t hash, std::size_t arity, const std::vector<Value>& values, std::size_t zero_arity_count) {
    auto& table = store().lists;
    auto range = table.equal_range(hash);
    for (auto it = range.first; it != range.second;) {
        if (auto existing = it->second.lock()) {
            if (existing->same_as(arity, values, zero_arity_count)) return existing;
            ++it;
        } else {
            it = table.erase(it);
        }
    }
    return ListPtr{};
}

/// The list alive with exactly these atoms, if there is one.
ListPtr find_interned(std::size_t arity, const std::vector<Value>& values, std::size_t zero_arity_count) {
    std::lock_guard<std::mutex> lock(store().mutex);
    return interned(AtomList::hash_of(arity, values, zero_arity_count), arity, values, zero_arity_count);
}

ListPtr intern(std::unique_ptr<AtomList> fresh) {
    std::lock_guard<std::mutex> lock(store().mutex);
    auto& table = store().lists;
    if (ListPtr existing = interned(fresh->hash(), fresh->arity(), fresh->values(), fresh->zero_arity_count()))
        return existing;
    ListPtr shared(fresh.release());
    table.emplace(shared->hash(), shared);
    sweep_dead_lists(table, store().lists_after_sweep);
    return shared;
}

functor_t situation_functor() {
    static const functor_t f = PL_new_functor(PL_new_atom("$golem_sit"), 1);
    return f;
}
functor_t do_functor() {
    static const functor_t f = PL_new_functor(PL_new_atom("do"), 2);
    return f;
}

/// The situation term the axioms are run on: s0, or do(A, Parent).
bool put_axiom_situation(term_t t, Node* n) {
    if (n->parent == nullptr) return PL_put_atom_chars(t, "s0");
    term_t action = PL_new_term_ref();
    term_t parent = PL_new_term_ref();
    term_t wrapped = PL_new_term_ref();
    return PL_recorded(n->action, action) && unify_node(parent, n->parent) &&
           PL_cons_functor(wrapped, situation_functor(), parent) && PL_cons_functor(t, do_functor(), action, wrapped);
}

/// While n's atoms are being computed, from its parent's: the check being
/// recorded, if any, is told (what it reads of the parent then follows
/// from what it reads of n).
class Filling {
public:
    explicit Filling(const Node* n) : recording_(check_recording()) {
        if (recording_ != nullptr) recording_->filling.push_back(n);
    }
    ~Filling() {
        if (recording_ != nullptr) recording_->filling.pop_back();
    }
    Filling(const Filling&) = delete;
    Filling& operator=(const Filling&) = delete;

private:
    CheckRecording* recording_;
};

/// Runs `predicate` (the axiom of fluent f of domain d, or its effects)
/// at the situation term `situation` (s0 or do(A, '$golem_sit'(Parent))),
/// a nested Prolog query, and appends its solutions' arguments to
/// *values, in order and with repetitions, as findall/3 would collect
/// them (without collecting and copying them); *count counts the
/// solutions.  False when the query could not run or raised (the
/// exception is left pending for the caller); nothing is appended then.
bool collect_solutions(DomainStore* d, std::size_t f, predicate_t predicate, term_t situation,
                       std::vector<Value>* out, std::size_t* out_count) {
    const functor_t functor = d->fluents[f];
    const std::size_t arity = PL_functor_arity(functor);
    fid_t fid = PL_open_foreign_frame();
    term_t args = PL_new_term_refs(arity + 1);
    std::vector<Value> values;
    std::size_t count = 0;
    enum class Fault { none, unbound, deep } fault = Fault::none;
    bool failed = !PL_put_term(args + arity, situation);
    qid_t q = failed ? 0 : PL_open_query(nullptr, PL_Q_PASS_EXCEPTION, predicate, args);
    failed = failed || q == 0;
    while (!failed && fault == Fault::none && PL_next_solution(q)) {
        ++count;
        for (std::size_t a = 0; a < arity; ++a) {
            Value v;
            const term_t arg = args + a;
            if (PL_is_compound(arg) && too_deep(arg)) {  // atoms and numbers are not deep
                fault = Fault::deep;
                break;
            }
            if (!to_value(arg, &v)) {
                fault = Fault::unbound;
                break;
            }
            if (v.kind == Value::Kind::Atom) PL_register_atom(static_cast<atom_t>(v.word));
            if (v.kind == Value::Kind::Compound) v.record = PL_record(arg);
            values.push_back(std::move(v));
        }
    }
    std::string atom_text = "?";
    if (fault == Fault::unbound) {
        term_t atom = PL_new_term_ref();
        char* text = nullptr;
        if (PL_cons_functor_v(atom, functor, args) && PL_get_chars(atom, &text, CVT_WRITEQ | BUF_STACK))
            atom_text = text;
    }
    const bool raised = q != 0 && PL_exception(q) != 0;
    if (q != 0) PL_cut_query(q);  // passes an exception on
    const bool collected = !failed && !raised && fault == Fault::none;
    if (!collected) {
        AtomList discard(arity, std::move(values));  // releases the values registered so far
        const std::string fluent = std::string(PL_atom_chars(PL_functor_name(functor))) + "/" + std::to_string(arity);
        if (fault == Fault::deep)
            raise("the axioms of fluent " + fluent + " give an atom with an argument nested deeper than " +
                  std::to_string(kMaxStoredDepth) +
                  " levels, which the native evaluator cannot store; use the regression evaluator");
        else if (fault == Fault::unbound)
            raise("the axioms of fluent " + fluent + " give an atom with unbound arguments, " + atom_text +
                  ", which the native evaluator cannot store; use the regression evaluator");
    } else {
        out->insert(out->end(), std::make_move_iterator(values.begin()), std::make_move_iterator(values.end()));
        *out_count += count;
    }
    PL_close_foreign_frame(fid);  // keep a pending exception; drop the rest
    return collected;
}

/// Gives back what the values from `from` on hold (their atoms'
/// registrations, their records).
void release_values(std::vector<Value>& values, std::size_t from) {
    for (std::size_t i = from; i < values.size(); ++i) {
        if (values[i].kind == Value::Kind::Atom) PL_unregister_atom(static_cast<atom_t>(values[i].word));
        if (values[i].kind == Value::Kind::Compound) PL_erase(values[i].record);
    }
}

/// The list of `count` atoms (flattened in `values`) of a fluent with
/// `arity` arguments, shared with an equal one if there is one.  The
/// values from `borrowed_from` on are another list's, not held yet
/// (frame_list copies its parent's): they are made the new list's own
/// only when no equal list is alive, as most often one is.
ListPtr finish_list(std::size_t arity, std::vector<Value> values, std::size_t count,
                    std::size_t borrowed_from = SIZE_MAX) {
    borrowed_from = std::min(borrowed_from, values.size());
    if (borrowed_from < values.size()) {
        if (ListPtr known = find_interned(arity, values, arity == 0 ? count : 0)) {
            values.resize(borrowed_from);
            release_values(values, 0);
            store().computed_lists.fetch_add(1, std::memory_order_relaxed);
            return known;
        }
        for (std::size_t i = borrowed_from; i < values.size(); ++i) {
            Value& v = values[i];
            if (v.kind == Value::Kind::Atom) PL_register_atom(static_cast<atom_t>(v.word));
            if (v.kind == Value::Kind::Compound) v.record = PL_duplicate_record(v.record);
        }
    }
    auto list = std::make_unique<AtomList>(arity, std::move(values));
    if (arity == 0) list->set_zero_arity_count(count);
    store().computed_lists.fetch_add(1, std::memory_order_relaxed);
    return intern(std::move(list));
}

/// Runs the axioms of fluent f of domain d at the situation term
/// `situation`; exceptions are left pending for the caller.  Null on
/// failure.
ListPtr compute_list_for(DomainStore* d, std::size_t f, term_t situation) {
    std::vector<Value> values;
    std::size_t count = 0;
    if (!collect_solutions(d, f, d->axioms[f], situation, &values, &count)) return nullptr;
    return finish_list(PL_functor_arity(d->fluents[f]), std::move(values), count);
}

/// Whether the action `name`(args) unifies with guard g's pattern, for
/// the fluent atom `tuple`: then the test A \= P rules the atom out.
bool guard_matches(const FrameGuard& g, atom_t name, std::size_t arity, const Value* args, const Value* tuple) {
    if (g.name != name || g.arguments.size() != arity) return false;
    const Value* fresh[kMaxFluentArity] = {};  // P's own variables, bound as they are met
    for (std::size_t i = 0; i < arity; ++i) {
        const FrameGuard::Argument& a = g.arguments[i];
        switch (a.kind) {
            case FrameGuard::Argument::Kind::Head:
                if (!(args[i] == tuple[a.index])) return false;
                break;
            case FrameGuard::Argument::Kind::Constant:
                if (!(args[i] == a.constant)) return false;
                break;
            case FrameGuard::Argument::Kind::Fresh:
                if (fresh[a.index] == nullptr)
                    fresh[a.index] = &args[i];
                else if (!(*fresh[a.index] == args[i]))
                    return false;
                break;
        }
    }
    return true;
}

/// The solutions of a frame's effects at do(A, parent), A = name(args),
/// by its rules: as Prolog runs the effects, appended to *out (atoms
/// registered) in the same order, with the same repetitions; *count
/// counts them.  A literal asks the parent as pl_holds answers the
/// effects' call of it (a ground one once, by ground_holds; otherwise the
/// matching atoms in order; a fluent without arguments as often as it
/// holds), and a check being recorded is told each question as pl_holds
/// tells it.  False with an exception pending.
class NativeEffects {
public:
    NativeEffects(Node* parent, std::vector<Value>* out, std::size_t* count)
        : parent_(parent), out_(out), count_(count), recording_(check_recording()) {}

    bool run(const std::vector<EffectRule>& rules, atom_t name, std::size_t arity, const Value* args) {
        for (const EffectRule& rule : rules) {
            if (rule.action != name || rule.action_arguments.size() != arity) continue;
            std::fill(std::begin(bound_), std::end(bound_), false);
            bool matched = true;
            for (std::size_t i = 0; i < arity && matched; ++i) matched = unify(rule.action_arguments[i], args[i]);
            if (matched && !solve(rule, 0)) return false;
        }
        return true;
    }

private:
    /// Binds or compares, as unifying the argument with an atom or integer.
    bool unify(const EffectRule::Argument& a, const Value& v) {
        if (!a.variable) return a.constant == v;
        if (bound_[a.index]) return bindings_[a.index] == v;
        bindings_[a.index] = v;
        bound_[a.index] = true;
        return true;
    }

    bool solve(const EffectRule& rule, std::size_t at) {
        if (at == rule.literals.size()) {
            for (const EffectRule::Argument& a : rule.head) {
                const Value& v = a.variable ? bindings_[a.index] : a.constant;
                if (v.kind == Value::Kind::Atom) PL_register_atom(static_cast<atom_t>(v.word));
                out_->push_back(v);
            }
            ++*count_;
            return true;
        }
        const EffectRule::Literal& literal = rule.literals[at];
        const std::size_t arity = literal.arguments.size();
        Value query[kMaxFluentArity];
        bool given[kMaxFluentArity] = {};
        bool ground = true;
        for (std::size_t a = 0; a < arity; ++a) {
            const EffectRule::Argument& arg = literal.arguments[a];
            given[a] = !arg.variable || bound_[arg.index];
            if (given[a]) query[a] = arg.variable ? bindings_[arg.index] : arg.constant;
            ground = ground && given[a];
        }
        if (arity > 0 && ground) {
            const std::optional<bool> holds = ground_holds(parent_, literal.fluent, query);
            if (!holds) return PL_exception(0) == 0;  // the axioms failed: no solution
            if (recording_ != nullptr)
                note_read(recording_, parent_, [&] { return ground_read(literal.fluent, arity, query, *holds); });
            return !*holds || solve(rule, at + 1);
        }
        const AtomList* list = list_at(parent_, literal.fluent);
        if (list == nullptr) return PL_exception(0) == 0;
        if (recording_ != nullptr)
            note_read(recording_, parent_, [&] { return read_of(*list, literal.fluent, arity, query, given); });
        if (arity == 0) {
            for (std::size_t i = 0; i < list->count(); ++i)
                if (!solve(rule, at + 1)) return false;
            return true;
        }
        for (std::size_t i = 0; i < list->count(); ++i) {
            const Value* t = list->tuple(i);
            bool match = true;
            for (std::size_t a = 0; a < arity && match; ++a) match = !given[a] || query[a] == t[a];
            if (!match) continue;
            std::uint32_t bound_here[kMaxFluentArity];
            std::size_t binds = 0;
            for (std::size_t a = 0; a < arity && match; ++a) {
                const EffectRule::Argument& arg = literal.arguments[a];
                if (given[a]) continue;
                if (!bound_[arg.index]) bound_here[binds++] = arg.index;
                match = unify(arg, t[a]);  // a variable met twice must match twice
            }
            if (match && !solve(rule, at + 1)) return false;
            for (std::size_t b = 0; b < binds; ++b) bound_[bound_here[b]] = false;
        }
        return true;
    }

    Node* parent_;
    std::vector<Value>* out_;
    std::size_t* count_;
    CheckRecording* recording_;
    Value bindings_[EffectRule::kMostVariables];
    bool bound_[EffectRule::kMostVariables] = {};
};

/// Fluent f's atoms at the situation term do(A, '$golem_sit'(parent)) by
/// its axiom's frame (prolog/golem/frame_axioms.pl): the solutions of the
/// axiom's effects, run in Prolog, then the parent's atoms, in order,
/// that no guard rules out, as the frame's clause would give them.  A
/// check being recorded is told what the axiom would ask of the parent,
/// in its order: the effects' questions, then the frame's call of the
/// fluent with no argument bound.  Empty when the frame does not apply
/// and the caller runs the whole axiom: no frame; a sensed action
/// (golem_observation's clauses apply to it); an action with an argument
/// other than an atom or an integer.  A null list: failure, or a pending
/// exception.
std::optional<ListPtr> frame_list(DomainStore* d, std::size_t f, Node* parent, term_t situation) {
    const std::optional<FrameAxiom>& frame = d->frames[f];
    if (!frame) return std::nullopt;
    static const atom_t sensed = PL_new_atom("sensed");
    term_t action = PL_new_term_ref();
    _PL_get_arg(1, situation, action);
    atom_t name = 0;
    size_t action_arity = 0;
    if (!PL_get_name_arity(action, &name, &action_arity) || action_arity > kMaxFluentArity) return std::nullopt;
    if (name == sensed && action_arity == 2) return std::nullopt;
    Value args[kMaxFluentArity];
    term_t arg = PL_new_term_ref();
    for (std::size_t i = 0; i < action_arity; ++i) {
        _PL_get_arg(i + 1, action, arg);
        if (!PL_is_atom(arg) && !PL_is_integer(arg)) return std::nullopt;
        if (!to_value(arg, &args[i])) return std::nullopt;
    }
    const std::size_t arity = PL_functor_arity(d->fluents[f]);
    std::vector<Value> values;
    std::size_t count = 0;
    if (frame->may_have_effects(name, action_arity)) {
        // (an integer too big for a word is a compound here, held by a record the rules do not make)
        const bool atomic = std::none_of(args, args + action_arity,
                                         [](const Value& v) { return v.kind == Value::Kind::Compound; });
        const bool given = frame->rules && atomic
                               ? NativeEffects(parent, &values, &count).run(*frame->rules, name, action_arity, args)
                               : collect_solutions(d, f, frame->effects, situation, &values, &count);
        if (!given) {
            AtomList discard(arity, std::move(values));  // releases the atoms given so far
            return ListPtr{};
        }
    }
    const AtomList* before = list_at(parent, f);
    if (before == nullptr && PL_exception(0) != 0) {
        AtomList discard(arity, std::move(values));
        return ListPtr{};
    }
    if (CheckRecording* recording = check_recording(); recording != nullptr && before != nullptr) {
        const bool none[kMaxFluentArity] = {};
        note_read(recording, parent, [&] { return read_of(*before, static_cast<std::uint32_t>(f), arity, nullptr, none); });
    }
    // (a parent whose axioms failed: the frame's call of the fluent fails too)
    const std::size_t parents = before == nullptr ? 0 : before->count();
    const auto ruled_out = [&](const Value* tuple) {
        return std::any_of(frame->guards.begin(), frame->guards.end(),
                           [&](const FrameGuard& g) { return guard_matches(g, name, action_arity, args, tuple); });
    };
    const std::size_t borrowed_from = values.size();  // the parent's atoms, held by it (retained) until finish_list
    if (arity == 0) {
        if (!ruled_out(nullptr)) count += parents;
    } else {
        values.reserve(values.size() + parents * arity);
        for (std::size_t i = 0; i < parents; ++i) {
            const Value* tuple = before->tuple(i);
            if (ruled_out(tuple)) continue;
            ++count;
            values.insert(values.end(), tuple, tuple + arity);
        }
    }
    store().framed_lists.fetch_add(1, std::memory_order_relaxed);
    return finish_list(arity, std::move(values), count, borrowed_from);
}

/// run(situation) on the situation term put(situation) makes, in a
/// foreign frame of its own that keeps a pending exception; an empty
/// result when the term cannot be made.
template <typename Put, typename Run>
auto at_situation(Put put, Run run) -> decltype(run(term_t{})) {
    fid_t fid = PL_open_foreign_frame();
    term_t situation = PL_new_term_ref();
    decltype(run(term_t{})) result{};
    if (put(situation)) result = run(situation);
    PL_close_foreign_frame(fid);  // keep a pending exception; drop the rest
    return result;
}

/// Fluent f's atoms at do(A, parent), by the axiom's frame if it applies
/// (frame_list), otherwise by running the whole axiom.
ListPtr successor_list(DomainStore* d, std::size_t f, Node* parent, term_t situation) {
    if (std::optional<ListPtr> framed = frame_list(d, f, parent, situation)) return *framed;
    return compute_list_for(d, f, situation);
}

/// Runs the axioms of fluent f at n.
ListPtr compute_list(Node* n, std::size_t f) {
    const Filling filling(n);
    return at_situation([n](term_t t) { return put_axiom_situation(t, n); },
                        [n, f](term_t situation) {
                            return n->parent == nullptr ? compute_list_for(n->domain, f, situation)
                                                        : successor_list(n->domain, f, n->parent, situation);
                        });
}

/// Fluent f's atoms at n, computing them (and, recursively, what the
/// axioms ask of the parent) if need be.
const AtomList* lazy_list_at(Node* n, std::size_t f) {
    if (const AtomList* known = n->lists[f].load(std::memory_order_acquire)) return known;
    ListPtr computed = compute_list(n, f);
    if (!computed) return nullptr;
    const AtomList* expected = nullptr;
    const AtomList* mine = computed.get();
    if (!n->lists[f].compare_exchange_strong(expected, mine, std::memory_order_acq_rel)) return expected;
    n->owners[f] = std::move(computed);
    return mine;
}

bool complete(const Node* n) {
    for (std::size_t f = 0; f < n->domain->fluents.size(); ++f)
        if (n->lists[f].load(std::memory_order_acquire) == nullptr) return false;
    return true;
}

/// Computing a list asks the parent, which may ask its parent: each level
/// is a nested Prolog query on the C stack.  A long history never asked
/// about (a situation built action by action without queries) is filled
/// in from its oldest incomplete ancestor down instead, all fluents at a
/// time, so that each computation finds its parent complete.
constexpr std::size_t kLazyDepth = 32;

const AtomList* list_at(Node* n, std::size_t f) {
    if (const AtomList* known = n->lists[f].load(std::memory_order_acquire)) return known;
    std::vector<Node*> incomplete;
    for (Node* m = n->parent; m != nullptr && !complete(m); m = m->parent) incomplete.push_back(m);
    if (incomplete.size() > kLazyDepth) {
        for (auto it = incomplete.rbegin(); it != incomplete.rend(); ++it)
            for (std::size_t g = 0; g < (*it)->domain->fluents.size(); ++g)
                if (!lazy_list_at(*it, g)) return nullptr;
    }
    return lazy_list_at(n, f);
}

/// A node whose atoms are not known yet is asked its ground atoms one by
/// one, each answered by running the fluent's axioms for that atom alone,
/// up to this many times; then its fluents' atoms are computed.  A world
/// the search only tests is asked a few atoms (the first tests and
/// preconditions of the rest of the program), and answering those is
/// cheaper than computing every atom of their fluents, a cost that grows
/// with the number of objects.
constexpr std::uint32_t kMaxProbes = 8;

/// Runs fluent f's axioms of domain d for the one ground atom `query` at
/// the situation term `situation` (a nested Prolog query, as
/// compute_list's); an exception is left pending.
std::optional<bool> run_axioms_for(DomainStore* d, std::size_t f, const Value* query, term_t situation) {
    const std::size_t arity = PL_functor_arity(d->fluents[f]);
    store().probed_atoms.fetch_add(1, std::memory_order_relaxed);
    term_t args = PL_new_term_refs(arity + 1);
    bool ok = PL_put_term(args + arity, situation);
    for (std::size_t a = 0; a < arity && ok; ++a)
        ok = query[a].kind == Value::Kind::Atom
                 ? PL_put_atom(args + a, static_cast<atom_t>(query[a].word))
                 : PL_put_int64(args + a, static_cast<int64_t>(query[a].word));
    std::optional<bool> holds;
    if (!ok) return holds;
    qid_t q = PL_open_query(nullptr, PL_Q_PASS_EXCEPTION, d->axioms[f], args);
    if (q != 0) {
        const bool found = PL_next_solution(q);
        if (found || PL_exception(q) == 0) holds = found;
        PL_cut_query(q);
    }
    return holds;
}

/// Runs fluent f's axioms at n for the one ground atom `query`.
std::optional<bool> probe(Node* n, std::size_t f, const Value* query) {
    const Filling filling(n);
    return at_situation([n](term_t t) { return put_axiom_situation(t, n); },
                        [&](term_t situation) { return run_axioms_for(n->domain, f, query, situation); });
}

bool probe_able(std::size_t arity, const Value* query) {
    for (std::size_t a = 0; a < arity; ++a)
        if (query[a].kind == Value::Kind::Compound) return false;
    return true;
}

/// Whether n may be asked ground atom `query` by its axioms: its parent's
/// atoms are all known (so the axioms' questions are lookups, with no
/// recursion up a history), the atom's arguments are atoms or numbers,
/// and n has not been probed kMaxProbes times yet.  While a check is
/// recorded, only its world is: a situation the check reached asks the
/// world other questions when probed than when its atoms are computed,
/// and a check must ask the same questions whatever the store knows.
bool may_probe(Node* n, std::size_t arity, const Value* query) {
    if (n->parent == nullptr || !complete(n->parent)) return false;
    if (const CheckRecording* r = check_recording(); r != nullptr && n != r->root) return false;
    if (!probe_able(arity, query)) return false;
    return n->probes.fetch_add(1, std::memory_order_relaxed) < kMaxProbes;
}

std::optional<bool> ground_holds(Node* n, std::size_t f, const Value* query) {
    if (const AtomList* known = n->lists[f].load(std::memory_order_acquire)) return known->contains(query);
    const std::size_t arity = PL_functor_arity(n->domain->fluents[f]);
    if (may_probe(n, arity, query)) return probe(n, f, query);
    const AtomList* list = list_at(n, f);
    if (list == nullptr) return std::nullopt;
    return list->contains(query);
}

/// do(action, '$golem_sit'(parent)), for a situation not made.
bool put_unmade_situation(term_t t, Node* parent, term_t action) {
    term_t node = PL_new_term_ref();
    term_t wrapped = PL_new_term_ref();
    return unify_node(node, parent) && PL_cons_functor(wrapped, situation_functor(), node) &&
           PL_cons_functor(t, do_functor(), action, wrapped);
}

void note_unmade_failure() { store().unmade_failures.fetch_add(1, std::memory_order_relaxed); }
void note_signature_collision() { store().signature_collisions.fetch_add(1, std::memory_order_relaxed); }
void note_remembered_atom() { store().remembered_atoms.fetch_add(1, std::memory_order_relaxed); }

/// While alive, the thread records into `recording` (when not null).
class RecordingScope {
public:
    explicit RecordingScope(CheckRecording* recording) : active_(recording != nullptr) {
        if (active_) check_recording() = recording;
    }
    ~RecordingScope() {
        if (active_) check_recording() = nullptr;
    }
    RecordingScope(const RecordingScope&) = delete;
    RecordingScope& operator=(const RecordingScope&) = delete;

private:
    bool active_;
};

bool may_probe_after(const Node* parent, std::size_t f, const Value* query) {
    return check_recording() == nullptr && complete(parent) &&
           probe_able(PL_functor_arity(parent->domain->fluents[f]), query);
}

std::optional<bool> ground_holds_after(Node* parent, term_t action, std::size_t f, const Value* query,
                                      std::uint32_t* probes, std::vector<Read>* reads, bool* tainted) {
    if (*probes >= kMaxProbes || !may_probe_after(parent, f, query)) return std::nullopt;
    ++*probes;
    CheckRecording recording;
    recording.root = parent;
    std::optional<bool> holds;
    {
        const RecordingScope scope(reads != nullptr ? &recording : nullptr);
        holds = at_situation([&](term_t t) { return put_unmade_situation(t, parent, action); },
                             [&](term_t situation) { return run_axioms_for(parent->domain, f, query, situation); });
    }
    if (reads != nullptr) {
        *reads = std::move(recording.reads);
        *tainted = recording.tainted;
    }
    return holds;
}

ListPtr list_after(Node* parent, term_t action, std::size_t f) {
    if (check_recording() != nullptr || !complete(parent)) return nullptr;
    return at_situation([&](term_t t) { return put_unmade_situation(t, parent, action); },
                        [&](term_t situation) { return successor_list(parent->domain, f, parent, situation); });
}

// ---------------------------------------------------------------------------
// Foreign predicates

/// An atom or an integer, kept as long as the store (an atom registered).
bool stored_constant(term_t arg, Value* out) {
    if (!to_value(arg, out) || out->kind == Value::Kind::Compound) return false;
    if (out->kind == Value::Kind::Atom) PL_register_atom(static_cast<atom_t>(out->word));  // the store lives on
    return true;
}

/// Kind(Arg), how frame_axioms.pl writes one argument: false when spec
/// is not of that form.
bool argument_spec(term_t spec, std::string* kind, term_t arg) {
    atom_t name = 0;
    size_t arity = 0;
    if (!PL_get_name_arity(spec, &name, &arity) || arity != 1 || !PL_get_arg(1, spec, arg)) return false;
    *kind = PL_atom_chars(name);
    return true;
}

/// One argument of a guard, from head(I), fresh(K) or value(C).
bool guard_argument(term_t spec, FrameGuard::Argument* out) {
    term_t arg = PL_new_term_ref();
    std::string kind;
    if (!argument_spec(spec, &kind, arg)) return false;
    int index = 0;
    if (kind == "head" || kind == "fresh") {
        if (!PL_get_integer(arg, &index) || index < 1) return false;
        out->kind = kind == "head" ? FrameGuard::Argument::Kind::Head : FrameGuard::Argument::Kind::Fresh;
        out->index = static_cast<std::uint32_t>(index - 1);
        return true;
    }
    if (kind != "value" || !stored_constant(arg, &out->constant)) return false;
    out->kind = FrameGuard::Argument::Kind::Constant;
    return true;
}

/// One argument of an effect rule, from var(K) or value(C), with at most
/// EffectRule::kMostVariables variables.
bool rule_argument(term_t spec, EffectRule::Argument* out) {
    term_t arg = PL_new_term_ref();
    std::string kind;
    if (!argument_spec(spec, &kind, arg)) return false;
    int index = 0;
    if (kind == "var") {
        if (!PL_get_integer(arg, &index) || index < 1 || static_cast<std::size_t>(index) > EffectRule::kMostVariables)
            return false;
        out->variable = true;
        out->index = static_cast<std::uint32_t>(index - 1);
        return true;
    }
    return kind == "value" && stored_constant(arg, &out->constant);
}

bool rule_arguments(term_t specs, std::vector<EffectRule::Argument>* out) {
    term_t tail = PL_copy_term_ref(specs);
    term_t spec = PL_new_term_ref();
    while (PL_get_list(tail, spec, tail)) {
        EffectRule::Argument a;
        if (!rule_argument(spec, &a)) return false;
        out->push_back(std::move(a));
    }
    return PL_get_nil(tail);
}

/// One rule(action(P, PArgs), Literals, Head) of effect_rules/3, its
/// literals' fluents those of d (false when one is not).
bool effect_rule(const DomainStore& d, term_t term, EffectRule* rule) {
    term_t action = PL_new_term_ref(), literals = PL_new_term_ref(), head = PL_new_term_ref();
    term_t part = PL_new_term_ref(), specs = PL_new_term_ref();
    if (!PL_get_arg(1, term, action) || !PL_get_arg(2, term, literals) || !PL_get_arg(3, term, head) ||
        !PL_get_arg(1, action, part) || !PL_get_atom(part, &rule->action) || !PL_get_arg(2, action, specs) ||
        !rule_arguments(specs, &rule->action_arguments) || !rule_arguments(head, &rule->head))
        return false;
    PL_register_atom(rule->action);  // the store lives on
    term_t literal = PL_new_term_ref();
    while (PL_get_list(literals, literal, literals)) {
        EffectRule::Literal l;
        atom_t fluent = 0;
        if (!PL_get_arg(1, literal, part) || !PL_get_atom(part, &fluent) || !PL_get_arg(2, literal, specs) ||
            !rule_arguments(specs, &l.arguments))
            return false;
        const auto found = d.index.find(PL_new_functor(fluent, l.arguments.size()));
        if (found == d.index.end()) return false;
        l.fluent = static_cast<std::uint32_t>(found->second);
        rule->literals.push_back(std::move(l));
    }
    return true;
}

/// What golem_frame_axioms:effect_rules/3 says of fluent `fluent` of d:
/// *rules is left unset when the effects are to be run in Prolog.  False
/// when the question raised (the exception is pending).
bool effect_rules_of(const DomainStore& d, functor_t fluent, std::optional<std::vector<EffectRule>>* rules) {
    static predicate_t effect_rules = PL_predicate("effect_rules", 3, "golem_frame_axioms");
    fid_t fid = PL_open_foreign_frame();
    term_t args = PL_new_term_refs(3);
    bool ok = PL_put_atom(args, d.module) &&
              PL_unify_term(args + 1, PL_FUNCTOR_CHARS, "/", 2, PL_ATOM, PL_functor_name(fluent), PL_INT,
                            static_cast<int>(PL_functor_arity(fluent)));
    qid_t q = ok ? PL_open_query(nullptr, PL_Q_PASS_EXCEPTION, effect_rules, args) : 0;
    ok = q != 0 && PL_next_solution(q);
    if (q != 0) PL_cut_query(q);
    term_t list = PL_new_term_ref();
    if (ok && PL_is_functor(args + 2, PL_new_functor(PL_new_atom("rules"), 1)) && PL_get_arg(1, args + 2, list)) {
        std::vector<EffectRule> found;
        term_t rule = PL_new_term_ref();
        bool understood = true;
        while (understood && PL_get_list(list, rule, list)) {
            EffectRule r;
            understood = effect_rule(d, rule, &r);
            found.push_back(std::move(r));
        }
        if (understood) *rules = std::move(found);  // else: Prolog runs them
    }
    PL_close_foreign_frame(fid);  // keep a pending exception
    return ok || PL_exception(0) == 0;
}

/// What golem_frame_axioms:frame_axiom/3 says of fluent `fluent` of
/// `module`: *frame is left empty when its axiom has no frame.  False
/// when the question raised (the exception is pending) or its answer
/// cannot be read.
bool frame_axiom_of(atom_t module, functor_t fluent, std::optional<FrameAxiom>* frame) {
    static predicate_t frame_axiom = PL_predicate("frame_axiom", 3, "golem_frame_axioms");
    fid_t fid = PL_open_foreign_frame();
    term_t args = PL_new_term_refs(3);
    bool ok = PL_put_atom(args, module) &&
              PL_unify_term(args + 1, PL_FUNCTOR_CHARS, "/", 2, PL_ATOM, PL_functor_name(fluent), PL_INT,
                            static_cast<int>(PL_functor_arity(fluent)));
    qid_t q = ok ? PL_open_query(nullptr, PL_Q_PASS_EXCEPTION, frame_axiom, args) : 0;
    ok = q != 0 && PL_next_solution(q);
    if (q != 0) PL_cut_query(q);
    atom_t none = 0;
    if (ok && !(PL_get_atom(args + 2, &none) && std::string(PL_atom_chars(none)) == "none")) {
        FrameAxiom found;
        term_t effects = PL_new_term_ref();
        term_t guards = PL_new_term_ref();
        term_t actions = PL_new_term_ref();
        atom_t effects_name = 0;
        ok = PL_get_arg(1, args + 2, effects) && PL_get_arg(2, args + 2, guards) &&
             PL_get_arg(3, args + 2, actions) && PL_get_atom(effects, &effects_name);
        if (ok && !PL_is_atom(actions)) {  // a list of Name/Arity; any: no list
            found.effect_actions.emplace();
            term_t action = PL_new_term_ref();
            term_t part = PL_new_term_ref();
            while (ok && PL_get_list(actions, action, actions)) {
                atom_t action_name = 0;
                int64_t action_arity = 0;
                ok = PL_get_arg(1, action, part) && PL_get_atom(part, &action_name) && PL_get_arg(2, action, part) &&
                     PL_get_int64(part, &action_arity) && action_arity >= 0;
                if (ok) {
                    PL_register_atom(action_name);  // the store lives on
                    found.effect_actions->emplace_back(action_name, static_cast<std::size_t>(action_arity));
                }
            }
        }
        if (ok && std::string(PL_atom_chars(effects_name)) != "none")
            found.effects = PL_pred(PL_new_functor(effects_name, PL_functor_arity(fluent) + 1), PL_new_module(module));
        term_t guard = PL_new_term_ref();
        term_t pattern = PL_new_term_ref();
        term_t spec = PL_new_term_ref();
        while (ok && PL_get_list(guards, guard, guards)) {
            FrameGuard g;
            term_t specs = PL_new_term_ref();
            ok = PL_get_arg(1, guard, pattern) && PL_get_atom(pattern, &g.name) && PL_get_arg(2, guard, specs);
            while (ok && PL_get_list(specs, spec, specs)) {
                FrameGuard::Argument a;
                ok = guard_argument(spec, &a);
                g.arguments.push_back(std::move(a));
            }
            found.guards.push_back(std::move(g));
        }
        if (ok) *frame = std::move(found);
    }
    PL_close_foreign_frame(fid);  // keep a pending exception
    return ok || PL_exception(0) == 0;  // an answer not understood: no frame
}

/// golem_native_root(+Module, -Root): the node of s0 for Module.
foreign_t pl_root(term_t module, term_t root) {
    taint_check();
    reclaim();
    atom_t m = 0;
    if (!PL_get_atom(module, &m)) return type_error("atom", module);
    DomainStore* d = nullptr;
    {
        std::lock_guard<std::mutex> lock(store().mutex);
        auto found = store().domains.find(m);
        if (found != store().domains.end()) d = found->second.get();
    }
    if (d == nullptr) {
        // The fluents, in declaration order.
        fid_t fid = PL_open_foreign_frame();
        term_t args = PL_new_term_refs(2);
        static predicate_t fluents = PL_predicate("golem_primitive_fluents", 2, "golem_embedding");
        auto fresh = std::make_unique<DomainStore>();
        fresh->module = m;
        int ok = PL_put_atom(args, m);
        qid_t q = ok ? PL_open_query(nullptr, PL_Q_PASS_EXCEPTION, fluents, args) : 0;
        ok = q != 0 && PL_next_solution(q);
        if (q != 0) PL_cut_query(q);
        if (ok) {
            term_t tail = PL_copy_term_ref(args + 1);
            term_t head = PL_new_term_ref();
            term_t name = PL_new_term_ref();
            term_t arity = PL_new_term_ref();
            while (PL_get_list(tail, head, tail)) {
                atom_t n = 0;
                int a = 0;
                if (!PL_get_arg(1, head, name) || !PL_get_arg(2, head, arity) || !PL_get_atom(name, &n) ||
                    !PL_get_integer(arity, &a))
                    continue;
                fresh->index.emplace(PL_new_functor(n, static_cast<size_t>(a)), fresh->fluents.size());
                fresh->fluents.push_back(PL_new_functor(n, static_cast<size_t>(a)));
                fresh->axioms.push_back(PL_pred(PL_new_functor(n, static_cast<size_t>(a) + 1), PL_new_module(m)));
            }
            for (std::size_t f = 0; ok && f < fresh->fluents.size(); ++f) {
                std::optional<FrameAxiom> frame;
                ok = frame_axiom_of(m, fresh->fluents[f], &frame);
                if (ok && frame && frame->effects != nullptr)
                    ok = effect_rules_of(*fresh, fresh->fluents[f], &frame->rules);
                fresh->frames.push_back(std::move(frame));
            }
        }
        PL_close_foreign_frame(fid);
        if (!ok) return FALSE;
        PL_register_atom(m);
        fresh->root = make_node(fresh.get(), nullptr, nullptr);
        retain(fresh->root);  // the domain keeps its root
        std::lock_guard<std::mutex> lock(store().mutex);
        auto [it, inserted] = store().domains.emplace(m, std::move(fresh));
        if (!inserted) {
            // another thread got there first: ours is dropped
        }
        d = it->second.get();
    }
    return unify_node(root, d->root);
}

/// golem_native_child(+Node, +Action, -Child): the node of do(Action, Node).
foreign_t pl_child(term_t node, term_t action, term_t child) {
    reclaim();
    Node* n = nullptr;
    if (!get_node(node, &n)) return type_error("golem_situation", node);
    record_t r = PL_record(action);
    if (r == nullptr) return FALSE;
    Node* c = make_node(n->domain, n, r);
    if (CheckRecording* recording = check_recording()) {
        if (n == recording->root || recording->reached.count(n) != 0)
            recording->reached.insert(c);
        else
            recording->tainted = true;
    }
    if (!unify_node(child, c)) {
        // not held by anyone: free it at once
        c->refs.store(1);
        release(c);
        return FALSE;
    }
    return TRUE;
}

/// golem_native_holds(+Node, ?Atom): Atom (a primitive fluent without its
/// situation argument) is true at Node, enumerated in the axioms' order.
foreign_t pl_holds(term_t node, term_t atom, control_t handle) {
    std::size_t start = 0;
    switch (PL_foreign_control(handle)) {
        case PL_FIRST_CALL: break;
        case PL_REDO: start = static_cast<std::size_t>(PL_foreign_context(handle)); break;
        case PL_PRUNED: return TRUE;
        default: return FALSE;
    }
    Node* n = nullptr;
    if (!get_node(node, &n)) return type_error("golem_situation", node);
    functor_t functor = 0;
    if (!PL_get_functor(atom, &functor)) return type_error("callable", atom);
    const auto found = n->domain->index.find(functor);
    if (found == n->domain->index.end())
        return raise(std::string("not a primitive fluent: ") + PL_atom_chars(PL_functor_name(functor)));
    const std::size_t arity = PL_functor_arity(functor);
    const auto fluent = static_cast<std::uint32_t>(found->second);
    CheckRecording* recording = start == 0 ? check_recording() : nullptr;

    if (arity == 0) {
        const AtomList* list = list_at(n, fluent);
        if (!list) return FALSE;  // exception pending, or the axioms failed
        if (recording != nullptr)
            note_read(recording, n, [&] { return read_of(*list, fluent, 0, nullptr, nullptr); });
        if (start >= list->count()) return FALSE;
        if (start + 1 == list->count()) return TRUE;
        PL_retry(static_cast<intptr_t>(start + 1));
    }

    // Which arguments are bound, and to what (fluents have few arguments).
    if (arity > kMaxFluentArity) return raise("fluents with more than 16 arguments are not supported natively");
    Value query[kMaxFluentArity];
    bool bound[kMaxFluentArity];
    bool all_bound = true;
    term_t arg = PL_new_term_ref();
    for (std::size_t a = 0; a < arity; ++a) {
        _PL_get_arg(a + 1, atom, arg);
        bound[a] = to_value(arg, &query[a]);
        all_bound = all_bound && bound[a];
    }
    if (all_bound) {
        const std::optional<bool> holds = ground_holds(n, fluent, query);
        if (!holds) return FALSE;  // exception pending
        if (recording != nullptr) note_read(recording, n, [&] { return ground_read(fluent, arity, query, *holds); });
        return *holds;
    }
    const AtomList* list = list_at(n, fluent);
    if (!list) return FALSE;  // exception pending, or the axioms failed
    if (recording != nullptr) note_read(recording, n, [&] { return read_of(*list, fluent, arity, query, bound); });

    const std::size_t count = list->count();
    for (std::size_t i = start; i < count; ++i) {
        const Value* t = list->tuple(i);
        bool match = true;
        for (std::size_t a = 0; a < arity && match; ++a) match = !bound[a] || query[a] == t[a];
        if (!match) continue;
        fid_t fid = PL_open_foreign_frame();
        bool unified = true;
        for (std::size_t a = 0; a < arity && unified; ++a) {
            if (bound[a]) continue;
            _PL_get_arg(a + 1, atom, arg);
            switch (t[a].kind) {
                case Value::Kind::Atom: unified = PL_unify_atom(arg, static_cast<atom_t>(t[a].word)); break;
                case Value::Kind::Integer:
                    unified = PL_unify_int64(arg, static_cast<int64_t>(t[a].word));
                    break;
                case Value::Kind::Compound: {
                    term_t value = PL_new_term_ref();
                    unified = PL_recorded(t[a].record, value) && PL_unify(arg, value);
                    break;
                }
            }
        }
        if (!unified) {
            PL_discard_foreign_frame(fid);
            continue;
        }
        PL_close_foreign_frame(fid);
        if (i + 1 == count) return TRUE;
        PL_retry(static_cast<intptr_t>(i + 1));
    }
    return FALSE;
}

/// golem_native_parent(+Node, -Parent, -Action): Node is do(Action, Parent).
foreign_t pl_parent(term_t node, term_t parent, term_t action) {
    taint_check();
    Node* n = nullptr;
    if (!get_node(node, &n)) return type_error("golem_situation", node);
    if (n->parent == nullptr) return FALSE;
    term_t a = PL_new_term_ref();
    return PL_recorded(n->action, a) && PL_unify(action, a) && unify_node(parent, n->parent);
}

/// golem_native_history(+Node, -Actions): the actions from s0, oldest first.
foreign_t pl_history(term_t node, term_t actions) {
    taint_check();
    Node* n = nullptr;
    if (!get_node(node, &n)) return type_error("golem_situation", node);
    term_t list = PL_new_term_ref();
    term_t a = PL_new_term_ref();
    PL_put_nil(list);
    for (Node* m = n; m->parent != nullptr; m = m->parent)
        if (!PL_recorded(m->action, a) || !PL_cons_list(list, a, list)) return FALSE;
    return PL_unify(actions, list);
}

/// golem_native_recent(+Node, +Limit, -Actions, -Length): the last Limit
/// actions (all when fewer), oldest first, and how many actions the
/// history has; without walking the whole history.
foreign_t pl_recent(term_t node, term_t limit, term_t actions, term_t length) {
    taint_check();
    Node* n = nullptr;
    if (!get_node(node, &n)) return type_error("golem_situation", node);
    size_t wanted = 0;
    if (!PL_get_size_ex(limit, &wanted)) return FALSE;
    term_t list = PL_new_term_ref();
    term_t a = PL_new_term_ref();
    PL_put_nil(list);
    // the list is built from its end, so the walk from the newest gives its last cells first
    std::vector<Node*> kept;
    for (Node* m = n; m->parent != nullptr && kept.size() < wanted; m = m->parent) kept.push_back(m);
    for (auto m = kept.begin(); m != kept.end(); ++m)
        if (!PL_recorded((*m)->action, a) || !PL_cons_list(list, a, list)) return FALSE;
    return PL_unify(actions, list) && PL_unify_uint64(length, n->depth);
}

}  // namespace internal

using namespace internal;

void register_predicates_of_search();
void register_predicates_of_check_memo();

void register_predicates() {
    PL_register_foreign_in_module("golem_native", "golem_native_root", 2, reinterpret_cast<pl_function_t>(pl_root), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_child", 3, reinterpret_cast<pl_function_t>(pl_child), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_holds", 2, reinterpret_cast<pl_function_t>(pl_holds),
                                  PL_FA_NONDETERMINISTIC);
    PL_register_foreign_in_module("golem_native", "golem_native_parent", 3, reinterpret_cast<pl_function_t>(pl_parent), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_history", 2,
                                  reinterpret_cast<pl_function_t>(pl_history), 0);
    PL_register_foreign_in_module("golem_native", "golem_native_recent", 4,
                                  reinterpret_cast<pl_function_t>(pl_recent), 0);
    register_predicates_of_search();
    register_predicates_of_check_memo();
}

NativeStoreStatistics statistics() {
    reclaim();
    NativeStoreStatistics s;
    s.live_nodes = store().live_nodes.load();
    s.created_nodes = store().created_nodes.load();
    s.computed_lists = store().computed_lists.load();
    s.probed_atoms = store().probed_atoms.load();
    s.unmade_failures = store().unmade_failures.load();
    s.signature_collisions = store().signature_collisions.load();
    s.remembered_atoms = store().remembered_atoms.load();
    s.framed_lists = store().framed_lists.load();
    std::lock_guard<std::mutex> lock(store().mutex);
    for (const auto& entry : store().lists)
        if (!entry.second.expired()) ++s.live_lists;
    s.list_table_entries = store().lists.size();
    return s;
}

}  // namespace golem::native
