// Internal: RAII and conversions for calling the embedded Prolog from
// C++.  Every query runs inside a Frame, every exception Prolog raises
// becomes a golem exception, and terms leave Prolog only as records or
// strings (term references die with their frame).
#pragma once

#include <SWI-Prolog.h>

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "golem/program.hpp"
#include "golem/situation.hpp"
#include "golem/term.hpp"

namespace golem {

struct MonitorOptions;

struct Term::Record {
    explicit Record(record_t r) : handle(r) {}
    ~Record();
    Record(const Record&) = delete;
    Record& operator=(const Record&) = delete;
    record_t handle;
};

namespace detail {

/// The library's way into the private parts of its public classes
/// (records behind terms, the evaluator's representation behind
/// situations, programs made from checked terms).
struct Access {
    static Term term(record_t record) { return Term(std::make_shared<const Term::Record>(record)); }
    static record_t handle(const Term& term) { return term.record_ ? term.record_->handle : nullptr; }
    static bool empty(const Term& term) { return !term.record_; }
    static Term none() { return Term(std::shared_ptr<const Term::Record>()); }
    static Situation situation(Term situation, Term context) { return Situation(std::move(situation), std::move(context)); }
    static const Term& term(const Situation& s) noexcept { return s.situation_; }
    static const Term& context(const Situation& s) noexcept { return s.context_; }
    static Program program(const Domain& domain, Term term, ProgramRole role) {
        return Program(domain, std::move(term), role);
    }
};

/// Attaches a Prolog engine to the calling thread unless it has one
/// (Runtime::instance() does this too, after starting Prolog).
void attach_engine_to_this_thread();

/// Lets Monitor::request_stop() interrupt a step (called once, when the
/// runtime starts).
void install_interrupt_handler();

/// A foreign frame: term references made inside it, and the bindings
/// queries made, are discarded when it goes out of scope.
class Frame {
public:
    Frame();
    ~Frame();
    Frame(const Frame&) = delete;
    Frame& operator=(const Frame&) = delete;

private:
    fid_t fid_;
};

/// `count` fresh term references (the arguments of a call).
class Args {
public:
    explicit Args(int count);
    term_t operator[](int i) const { return base_ + static_cast<term_t>(i); }
    term_t base() const { return base_; }

private:
    term_t base_;
};

/// The predicate Module:Name/Arity (looked up once per call site).
predicate_t predicate(const char* module, const char* name, int arity);

/// Runs the predicate once on `args` (a block of term references from
/// Args).  Returns whether it succeeded; throws the golem exception that
/// matches a Prolog exception.
bool call_once(predicate_t pred, term_t args);

/// Like call_once, for goals that must succeed: failure is a PrologError
/// naming `what`.
void call_det(predicate_t pred, term_t args, const char* what);

void put_string(term_t t, std::string_view text);
void put_atom(term_t t, std::string_view name);
void put_term(term_t t, const Term& term);
/// The text of an atom or string (UTF-8).
std::string text_of(term_t t);
/// The term as writeq writes it (UTF-8).
std::string writeq(term_t t);
/// A record of the term, for keeping it after the frame.
Term record(term_t t);

/// An input argument of a Call: a recorded term, an atom, a string, a
/// number, a list of terms, or an option list [name(value), ...].
class In {
public:
    In(const Term& term);  // NOLINT(google-explicit-constructor): terms are the usual input
    static In atom(std::string_view name);
    static In text(std::string_view text);
    static In integer(long long value);
    static In real(double value);
    static In terms(const std::vector<Term>& list);
    static In texts(const std::vector<std::string>& list);
    static In list(std::vector<In> elements);
    static In compound(const std::string& name, std::vector<In> arguments);
    /// A term reference that lives longer than the Call it is given to
    /// (the output of an enclosing Call).
    static In ref(term_t t);
    static In options(std::initializer_list<std::pair<const char*, In>> options);
    void put(term_t t) const { put_(t); }

private:
    explicit In(std::function<void(term_t)> put) : put_(std::move(put)) {}
    std::function<void(term_t)> put_;
};

/// Whether a Call's goal must succeed (Det: failure is an internal
/// PrologError naming the predicate) or may fail (Semidet: see
/// succeeded()).
enum class Determinism { Det, Semidet };

/// One call of Module:Name/(inputs + outputs) in a frame of its own
/// (Module is golem_embedding unless said otherwise: the test support and
/// golem-bench call their own helper modules): the inputs are its first
/// arguments, the outputs follow.  The outputs can be read while the Call
/// lives; Prolog's exceptions become golem exceptions.
class Call {
public:
    Call(const char* name, std::initializer_list<In> inputs, int outputs = 1,
         Determinism determinism = Determinism::Det, const char* module = "golem_embedding");
    Call(const Call&) = delete;
    Call& operator=(const Call&) = delete;

    bool succeeded() const noexcept { return succeeded_; }
    /// Output i (0 is the first output).
    term_t out(int i = 0) const { return base_ + static_cast<term_t>(inputs_ + i); }

private:
    struct Started {
        Started();  // Prolog runs before the frame opens
    };
    Started started_;
    Frame frame_;
    term_t base_;
    int inputs_;
    bool succeeded_;
};

/// The Prolog context (golem_context/2) of a monitor with these options;
/// UsageError for an option out of range.
Term monitor_context(const Domain& domain, const MonitorOptions& options);

/// The value of `key` in the dict `dict` (a PrologError when it has none).
term_t field(term_t dict, const char* key);
/// An atom's name (an internal PrologError for anything else).
std::string atom_of(term_t t);
/// Records of the elements of a proper list.
std::vector<Term> records(term_t list);
/// The elements of a proper list as writeq writes them.
std::vector<std::string> writeqs(term_t list);
/// The elements of a proper list, one term reference each, in order.
template <typename F>
void for_each_element(term_t list, F&& f) {
    term_t tail = PL_copy_term_ref(list);
    term_t head = PL_new_term_ref();
    while (PL_get_list(tail, head, tail)) f(head);
}

}  // namespace detail
}  // namespace golem
