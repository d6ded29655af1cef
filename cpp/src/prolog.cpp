#include "prolog.hpp"

#include <cstdint>
#include <cstring>
#include <memory>

#include "golem/error.hpp"
#include "golem/runtime.hpp"

namespace golem {

Term::Record::~Record() {
    // A record may be dropped on a thread that has not used golem yet.
    detail::attach_engine_to_this_thread();
    PL_erase(handle);
}

namespace detail {

Frame::Frame() : fid_(PL_open_foreign_frame()) {
    if (fid_ == 0) throw PrologError("cannot open a Prolog frame (out of local stack)");
}

Frame::~Frame() { PL_discard_foreign_frame(fid_); }

Args::Args(int count) : base_(PL_new_term_refs(count)) {
    if (base_ == 0) throw PrologError("cannot create Prolog term references");
}

predicate_t predicate(const char* module, const char* name, int arity) {
    return PL_predicate(name, arity, module);
}

namespace {

/// Releases the text buffers PL_get_nchars(..., BUF_STACK) makes while it
/// lives.  Prolog frees them when a foreign predicate returns, but golem's
/// C++ calls are not foreign predicates: without this, every text fetched
/// would stay allocated for the life of the thread.
class StringBuffers {
public:
    StringBuffers() { PL_mark_string_buffers(&mark_); }
    ~StringBuffers() { PL_release_string_buffers_from_mark(mark_); }
    StringBuffers(const StringBuffers&) = delete;
    StringBuffers& operator=(const StringBuffers&) = delete;

private:
    buf_mark_t mark_{};
};

std::string fetch_text(term_t t) {
    StringBuffers buffers;
    char* s = nullptr;
    size_t len = 0;
    if (!PL_get_nchars(t, &len, &s, CVT_ATOM | CVT_STRING | BUF_STACK | REP_UTF8)) return {};
    return std::string(s, len);
}

std::size_t fetch_size(term_t t) {
    int64_t v = 0;
    return PL_get_int64(t, &v) && v > 0 ? static_cast<std::size_t>(v) : 0;
}

/// Throws the golem exception for a recorded Prolog exception.
[[noreturn]] void throw_recorded_exception(record_t recorded) {
    const Term guard = Access::term(recorded);  // erased on every path
    Frame frame;
    Args a(5);
    PL_recorded(recorded, a[0]);
    static predicate_t info = predicate("golem_embedding", "golem_error_info", 5);
    qid_t q = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG, info, a.base());
    const bool described = q != 0 && PL_next_solution(q);
    std::string kind = described ? fetch_text(a[1]) : "prolog";
    std::string file = described ? fetch_text(a[2]) : "";
    std::size_t line = described ? fetch_size(a[3]) : 0;
    std::string message = described ? fetch_text(a[4]) : "a Prolog error that could not be described";
    if (q != 0) PL_close_query(q);
    if (kind == "load") throw LoadError(file, line, message);
    if (kind == "program") throw ProgramError(message);
    if (kind == "budget") throw BudgetError(message);
    if (kind == "interrupted") throw Interrupted(message);
    throw PrologError(message);
}

}  // namespace

bool call_once(predicate_t pred, term_t args) {
    qid_t q = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG, pred, args);
    if (q == 0) throw PrologError("cannot open a Prolog query");
    const int ok = PL_next_solution(q);
    if (!ok) {
        if (term_t ex = PL_exception(q)) {
            record_t recorded = PL_record(ex);
            PL_close_query(q);
            throw_recorded_exception(recorded);
        }
    }
    PL_cut_query(q);  // keep the bindings of the answer
    return ok != 0;
}

void call_det(predicate_t pred, term_t args, const char* what) {
    if (!call_once(pred, args)) throw PrologError(std::string("internal error: ") + what + " failed");
}

void put_string(term_t t, std::string_view text) {
    if (!PL_put_chars(t, PL_STRING | REP_UTF8, text.size(), text.data()))
        throw PrologError("cannot pass text to Prolog");
}

void put_atom(term_t t, std::string_view name) {
    if (!PL_put_chars(t, PL_ATOM | REP_UTF8, name.size(), name.data()))
        throw PrologError("cannot pass an atom to Prolog");
}

void put_term(term_t t, const Term& term) {
    if (!PL_recorded(Access::handle(term), t)) throw PrologError("cannot restore a recorded term");
}

std::string text_of(term_t t) { return fetch_text(t); }

std::string writeq(term_t t) {
    // SWI-Prolog's writer recurses in C: a term built at run time may be
    // deeper than its stack, so the writer is bounded (golem_input_limits).
    static const predicate_t bounded = PL_predicate("bounded_writeq", 2, "golem_input_limits");
    const Frame frame;
    const term_t args = PL_new_term_refs(2);
    if (!PL_put_term(args, t)) throw PrologError("cannot write a Prolog term");
    call_det(bounded, args, "bounded_writeq/2");
    return fetch_text(args + 1);
}

Term record(term_t t) {
    record_t r = PL_record(t);
    if (r == nullptr) throw PrologError("cannot record a Prolog term");
    return Access::term(r);
}

In::In(const Term& term) : put_([term](term_t t) { put_term(t, term); }) {}

In In::atom(std::string_view name) {
    return In([name = std::string(name)](term_t t) { put_atom(t, name); });
}

In In::text(std::string_view text) {
    return In([text = std::string(text)](term_t t) { put_string(t, text); });
}

In In::integer(long long value) {
    return In([value](term_t t) {
        if (!PL_put_int64(t, static_cast<int64_t>(value))) throw PrologError("cannot pass an integer to Prolog");
    });
}

In In::real(double value) {
    return In([value](term_t t) {
        if (!PL_put_float(t, value)) throw PrologError("cannot pass a number to Prolog");
    });
}

namespace {
/// A Prolog list of the inputs, built from its end.
void put_list(term_t t, const std::vector<In>& elements) {
    PL_put_nil(t);
    term_t element = PL_new_term_ref();
    for (auto e = elements.rbegin(); e != elements.rend(); ++e) {
        e->put(element);
        if (!PL_cons_list(t, element, t)) throw PrologError("cannot build a Prolog list");
    }
}
}  // namespace

In In::terms(const std::vector<Term>& list) {
    return In([list](term_t t) { put_list(t, std::vector<In>(list.begin(), list.end())); });
}

In In::texts(const std::vector<std::string>& list) {
    return In([list](term_t t) {
        std::vector<In> elements;
        for (const auto& s : list) elements.push_back(In::text(s));
        put_list(t, elements);
    });
}

In In::list(std::vector<In> elements) {
    return In([elements = std::move(elements)](term_t t) { put_list(t, elements); });
}

In In::compound(const std::string& name, std::vector<In> arguments) {
    return In([name, arguments = std::move(arguments)](term_t t) {
        const term_t args = PL_new_term_refs(static_cast<int>(arguments.size()));
        for (std::size_t i = 0; i < arguments.size(); ++i) arguments[i].put(args + static_cast<term_t>(i));
        if (!PL_cons_functor_v(t, PL_new_functor(PL_new_atom(name.c_str()), arguments.size()), args))
            throw PrologError("cannot build a compound term");
    });
}

In In::ref(term_t ref) {
    return In([ref](term_t t) {
        if (!PL_put_term(t, ref)) throw PrologError("cannot pass a term to Prolog");
    });
}

In In::options(std::initializer_list<std::pair<const char*, In>> options) {
    std::vector<std::pair<std::string, In>> kept(options.begin(), options.end());
    return In([kept](term_t t) {
        std::vector<In> elements;
        for (const auto& [name, value] : kept)
            elements.push_back(In([name = name, value = value](term_t option) {
                term_t v = PL_new_term_ref();
                value.put(v);
                if (!PL_cons_functor(option, PL_new_functor(PL_new_atom(name.c_str()), 1), v))
                    throw PrologError("cannot build an option");
            }));
        put_list(t, elements);
    });
}

Call::Started::Started() { Runtime::instance(); }

Call::Call(const char* name, std::initializer_list<In> inputs, int outputs, Determinism determinism, const char* module)
    : base_(PL_new_term_refs(static_cast<int>(inputs.size()) + outputs)), inputs_(static_cast<int>(inputs.size())) {
    if (base_ == 0) throw PrologError("cannot create Prolog term references");
    int i = 0;
    for (const auto& in : inputs) in.put(base_ + static_cast<term_t>(i++));
    const predicate_t pred = PL_predicate(name, inputs_ + outputs, module);
    succeeded_ = call_once(pred, base_);
    if (!succeeded_ && determinism == Determinism::Det)
        throw PrologError(std::string("internal error: ") + module + ":" + name + " failed");
}

term_t field(term_t dict, const char* key) {
    term_t value = PL_new_term_ref();
    const atom_t k = PL_new_atom(key);
    const bool found = PL_get_dict_key(k, dict, value) != 0;
    PL_unregister_atom(k);
    if (!found) throw PrologError(std::string("internal error: the embedding's answer has no field ") + key);
    return value;
}

std::string atom_of(term_t t) {
    atom_t a = 0;
    if (!PL_get_atom(t, &a)) throw PrologError("internal error: the embedding answered " + writeq(t) + ", not an atom");
    return PL_atom_chars(a);
}

std::vector<Term> records(term_t list) {
    std::vector<Term> out;
    for_each_element(list, [&](term_t e) { out.push_back(record(e)); });
    return out;
}

std::vector<std::string> writeqs(term_t list) {
    std::vector<std::string> out;
    for_each_element(list, [&](term_t e) { out.push_back(writeq(e)); });
    return out;
}

}  // namespace detail
}  // namespace golem
