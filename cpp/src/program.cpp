#include "golem/program.hpp"

#include "golem/error.hpp"
#include "prolog.hpp"

namespace golem {

namespace {

const char* role_name(ProgramRole role) { return role == ProgramRole::Robot ? "robot" : "exogenous"; }

Term read_program(const Domain& domain, std::string_view text, ProgramRole role) {
    const detail::Call read("golem_read_program",
                            {detail::In::text(text), detail::In::atom(domain.module()), detail::In::atom(role_name(role))});
    return detail::record(read.out());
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
    const detail::Call sequence("golem_sequence_programs", {detail::In::terms({})});  // noOp
    return Program(domain, detail::record(sequence.out()), ProgramRole::Exogenous);
}

Program Program::sequence(const Domain& domain, const std::vector<Program>& programs) {
    std::vector<Term> terms;
    for (const auto& p : programs) {
        if (p.role() != ProgramRole::Exogenous) throw UsageError("Program::sequence takes exogenous programs");
        terms.push_back(p.term());
    }
    const detail::Call sequence("golem_sequence_programs", {detail::In::terms(terms)});
    return Program(domain, detail::record(sequence.out()), ProgramRole::Exogenous);
}

Program Program::from_term(const Domain& domain, const Term& term, ProgramRole role) {
    try {
        const detail::Call check("golem_check_program",
                                 {term, detail::In::atom(domain.module()), detail::In::atom(role_name(role))}, 0);
    } catch (const ProgramError& e) {
        if (role == ProgramRole::Exogenous) throw ExogenousError(e.what());
        throw;
    }
    return Program(domain, term, role);
}

bool Program::is_no_op() const { return role_ == ProgramRole::Exogenous && term_.to_string() == "noOp"; }

std::string Program::to_string() const {
    return detail::text_of(detail::Call("golem_program_writeq", {term_}).out());
}

std::string Program::paper_text() const { return detail::text_of(detail::Call("golem_program_text", {term_}).out()); }

}  // namespace golem
