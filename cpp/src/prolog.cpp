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
    auto guard = std::make_unique<Term::Record>(recorded);  // erased on every path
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
    if (!PL_recorded(term.record()->handle, t)) throw PrologError("cannot restore a recorded term");
}

std::string text_of(term_t t) { return fetch_text(t); }

std::string writeq(term_t t) {
    StringBuffers buffers;
    char* s = nullptr;
    size_t len = 0;
    if (!PL_get_nchars(t, &len, &s, CVT_WRITEQ | BUF_STACK | REP_UTF8))
        throw PrologError("cannot write a Prolog term");
    return std::string(s, len);
}

Term record(term_t t) {
    record_t r = PL_record(t);
    if (r == nullptr) throw PrologError("cannot record a Prolog term");
    return Term(std::make_shared<const Term::Record>(r));
}

}  // namespace detail
}  // namespace golem
