#include "golem/program.hpp"

#include "golem/error.hpp"
#include "golem/runtime.hpp"
#include "prolog.hpp"

namespace golem {

namespace {

const char* role_name(ProgramRole role) { return role == ProgramRole::Robot ? "robot" : "exogenous"; }

Term read_program(const Domain& domain, std::string_view text, ProgramRole role) {
    Runtime::instance();
    detail::Frame frame;
    detail::Args a(4);
    detail::put_string(a[0], text);
    detail::put_atom(a[1], domain.module());
    detail::put_atom(a[2], role_name(role));
    static predicate_t read = detail::predicate("golem_embedding", "golem_read_program", 4);
    detail::call_det(read, a.base(), "reading a program");
    return detail::record(a[3]);
}

}  // namespace

Program Program::parse(const Domain& domain, std::string_view text) {
    return Program(domain, read_program(domain, text, ProgramRole::Robot), ProgramRole::Robot);
}

Program Program::parse_exogenous(const Domain& domain, std::string_view text) {
    try {
        return Program(domain, read_program(domain, text, ProgramRole::Exogenous), ProgramRole::Exogenous);
    } catch (const ProgramError& e) {
        throw ExogenousError(e.what());
    }
}

Program Program::no_op(const Domain& domain) {
    Runtime::instance();
    detail::Frame frame;
    term_t t = PL_new_term_ref();
    detail::put_atom(t, "noOp");
    return Program(domain, detail::record(t), ProgramRole::Exogenous);
}

Program Program::sequence(const Domain& domain, const std::vector<Program>& programs) {
    Runtime::instance();
    detail::Frame frame;
    detail::Args a(2);
    term_t list = a[0];
    PL_put_nil(list);
    term_t element = PL_new_term_ref();
    for (auto p = programs.rbegin(); p != programs.rend(); ++p) {
        if (p->role() != ProgramRole::Exogenous) throw UsageError("Program::sequence takes exogenous programs");
        detail::put_term(element, p->term());
        if (!PL_cons_list(list, element, list)) throw PrologError("cannot build a list of programs");
    }
    static predicate_t sequence = detail::predicate("golem_embedding", "golem_sequence_programs", 2);
    detail::call_det(sequence, a.base(), "sequencing programs");
    return Program(domain, detail::record(a[1]), ProgramRole::Exogenous);
}

Program Program::from_term(const Domain& domain, const Term& term, ProgramRole role) {
    Runtime::instance();
    detail::Frame frame;
    detail::Args a(3);
    detail::put_term(a[0], term);
    detail::put_atom(a[1], domain.module());
    detail::put_atom(a[2], role_name(role));
    static predicate_t check = detail::predicate("golem_embedding", "golem_check_program", 3);
    try {
        detail::call_det(check, a.base(), "checking a program");
    } catch (const ProgramError& e) {
        if (role == ProgramRole::Exogenous) throw ExogenousError(e.what());
        throw;
    }
    return Program(domain, term, role);
}

bool Program::is_no_op() const { return role_ == ProgramRole::Exogenous && term_.to_string() == "noOp"; }

namespace {
/// The program printed by a golem_embedding printer (Prog, -String).
std::string printed(const Term& program, predicate_t printer) {
    Runtime::instance();
    detail::Frame frame;
    detail::Args a(2);
    detail::put_term(a[0], program);
    detail::call_det(printer, a.base(), "printing a program");
    return detail::text_of(a[1]);
}
}  // namespace

std::string Program::to_string() const {
    static predicate_t writeq = detail::predicate("golem_embedding", "golem_program_writeq", 2);
    return printed(term_, writeq);
}

std::string Program::paper_text() const {
    static predicate_t text = detail::predicate("golem_embedding", "golem_program_text", 2);
    return printed(term_, text);
}

}  // namespace golem
