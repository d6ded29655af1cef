// Internal: RAII and conversions for calling the embedded Prolog from
// C++.  Every query runs inside a Frame, every exception Prolog raises
// becomes a golem exception, and terms leave Prolog only as records or
// strings (term references die with their frame).
#pragma once

#include <SWI-Prolog.h>

#include <string>
#include <string_view>

#include "golem/term.hpp"

namespace golem {

struct Term::Record {
    explicit Record(record_t r) : handle(r) {}
    ~Record();
    Record(const Record&) = delete;
    Record& operator=(const Record&) = delete;
    record_t handle;
};

namespace detail {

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
/// The elements of a proper list, one term reference each, in order.
template <typename F>
void for_each_element(term_t list, F&& f) {
    term_t tail = PL_copy_term_ref(list);
    term_t head = PL_new_term_ref();
    while (PL_get_list(tail, head, tail)) f(head);
}

}  // namespace detail
}  // namespace golem
