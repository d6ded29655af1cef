#include "golem/build.hpp"

#include <cctype>

#include "golem/error.hpp"
#include "golem/program.hpp"

namespace golem::build {

namespace {

bool is_plain_atom(const std::string& s) {
    if (s.empty() || std::islower(static_cast<unsigned char>(s[0])) == 0) return false;
    for (char c : s)
        if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
    return true;
}

std::string quoted_atom(const std::string& s) {
    if (is_plain_atom(s)) return s;
    std::string q = "'";
    for (char c : s) {
        if (c == '\'' || c == '\\') q += '\\';
        q += c;
    }
    return q + "'";
}

std::string compound(const std::string& name, const std::vector<Arg>& args) {
    std::string text = quoted_atom(name);
    if (args.empty()) return text;
    text += '(';
    for (std::size_t i = 0; i < args.size(); ++i) text += (i > 0 ? "," : "") + args[i].text();
    return text + ')';
}

template <typename T>
std::string joined(std::initializer_list<T> parts, const char* op, const char* empty) {
    if (parts.size() == 0) return empty;
    std::string text = "(";
    bool first = true;
    for (const auto& p : parts) {
        text += (first ? "" : op) + std::string("(") + p.text() + ")";
        first = false;
    }
    return text + ")";
}

}  // namespace

Arg::Arg(const char* atom) : text_(quoted_atom(atom)) {}
Arg::Arg(const std::string& atom) : text_(quoted_atom(atom)) {}
Arg::Arg(long long number) : text_(std::to_string(number)) {}

Condition atom(const std::string& name, const std::vector<Arg>& args) { return Condition(compound(name, args)); }
Condition neg(const Condition& c) { return Condition("neg(" + c.text() + ")"); }
Condition all_of(std::initializer_list<Condition> cs) { return Condition(joined(cs, " & ", "true")); }
Condition any_of(std::initializer_list<Condition> cs) { return Condition(joined(cs, " v ", "false")); }
Condition implies(const Condition& a, const Condition& b) {
    return Condition("((" + a.text() + ") => (" + b.text() + "))");
}
Condition iff(const Condition& a, const Condition& b) {
    return Condition("((" + a.text() + ") <=> (" + b.text() + "))");
}
Condition some(const std::string& variable, const Condition& c) {
    return Condition("some(" + quoted_atom(variable) + ", " + c.text() + ")");
}
Condition all(const std::string& variable, const Condition& c) {
    return Condition("all(" + quoted_atom(variable) + ", " + c.text() + ")");
}

Part::Part(const Expr& program) : text_(program.text()) {}
Part::Part(const Condition& condition) : text_(condition.text()) {}
Part::Part(const Binder& binder) : text_(quoted_atom(binder.name)) {}
Part::Part(const std::vector<Expr>& programs) {
    text_ = "[";
    for (std::size_t i = 0; i < programs.size(); ++i) text_ += (i ? ", " : "") + programs[i].text();
    text_ += ']';
}

Expr construct(const std::string& name, std::initializer_list<Part> parts) {
    std::string text = quoted_atom(name);
    if (parts.size() == 0) return Expr(text);
    text += '(';
    bool first = true;
    for (const auto& p : parts) {
        text += (first ? "" : ", ") + p.text();
        first = false;
    }
    return Expr(text + ')');
}

Expr nil() { return construct("nil", {}); }
Expr action(const std::string& name, const std::vector<Arg>& args) { return Expr(compound(name, args)); }
Expr call(const std::string& name, const std::vector<Arg>& args) { return Expr(compound(name, args)); }
Expr test(const Condition& c) { return construct("?", {c}); }
Expr seq(std::initializer_list<Expr> steps) { return Expr(joined(steps, " : ", "nil")); }
Expr choice(std::initializer_list<Expr> branches) {
    if (branches.size() == 0) throw UsageError("a choice needs at least one branch");
    return Expr(joined(branches, " | ", ""));
}
Expr pi(const std::string& variable, const Expr& body) { return construct("pi", {Binder{variable}, body}); }
Expr star(const Expr& body) { return construct("star", {body}); }
Expr if_then_else(const Condition& c, const Expr& then_part, const Expr& else_part) {
    return construct("if", {c, then_part, else_part});
}
Expr while_loop(const Condition& c, const Expr& body) { return construct("while", {c, body}); }
Expr conc(const Expr& first, const Expr& second) { return construct("conc", {first, second}); }
Expr pconc(const Expr& first, const Expr& second) { return construct("pconc", {first, second}); }
Expr iconc(const Expr& body) { return construct("iconc", {body}); }
Expr interrupt(const Condition& c, const Expr& body) { return construct("interrupt", {c, body}); }
Expr interrupt(const std::string& variable, const Condition& c, const Expr& body) {
    return construct("interrupt", {Binder{variable}, c, body});
}
Expr prioritized_interrupts(const std::vector<Expr>& interrupts) {
    return construct("prioritized_interrupts", {interrupts});
}
Expr search(const Expr& body) { return construct("search", {body}); }

Program program(const Domain& domain, const Expr& expr) { return Program::parse(domain, expr.text()); }
Program exogenous_program(const Domain& domain, const Expr& expr) {
    return Program::parse_exogenous(domain, expr.text());
}

}  // namespace golem::build
