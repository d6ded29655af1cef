#include "golem/trace.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <ostream>

#include "golem/error.hpp"
#include "golem/monitor.hpp"
#include "options_json.hpp"
#include "prolog.hpp"

namespace golem {

namespace {

// Keys stay in the order written, so every line starts with its event.
using json = nlohmann::ordered_json;

json strings(const std::vector<Term>& terms) {
    json list = json::array();
    for (const auto& t : terms) list.push_back(t.to_string());
    return list;
}


/// The situation's last `limit` actions as writeq writes them (0: all),
/// and how many came before them.
std::pair<json, std::size_t> situation_json(const Situation& situation, std::size_t limit) {
    const detail::Call texts("golem_situation_texts",
                             {detail::Access::term(situation), detail::In::integer(static_cast<long long>(limit)),
                              detail::Access::context(situation)},
                             2);
    json list = json::array();
    detail::for_each_element(texts.out(0), [&](term_t text) { list.push_back(detail::text_of(text)); });
    int64_t earlier = 0;
    if (!PL_get_int64(texts.out(1), &earlier)) throw golem::PrologError("internal error: golem_situation_texts gave no count");
    return {list, static_cast<std::size_t>(earlier)};
}

/// Flushes the trace; a trace that cannot be written is an error, not
/// a silent loss (disk full, output closed, reader gone).
void flush(std::ostream& out) {
    out.flush();
    if (!out) {
        const int error = errno;
        throw Error(std::string("the trace could not be written") +
                    (error != 0 ? std::string(" (") + std::strerror(error) + ")" : std::string()));
    }
}

void emit(std::ostream& out, const json& event) {
    out << event.dump(-1, ' ', false, json::error_handler_t::replace) << '\n';
    flush(out);
}

}  // namespace

void TextTrace::on_step(const Step& step) {
    out_ << "Program state = " << step.program.paper_text() << '\n'
         << "Current situation: " << step.situation.to_string(situation_limit_) << '\n';
    flush(out_);
}

void TextTrace::on_action_failed(const Step&, const ActionFailure& failure) {
    out_ << "The world did not do " << failure.action.to_string()
         << (failure.message.empty() ? "" : ": " + failure.message) << ".\n";
    flush(out_);
}

void TextTrace::on_exogenous(const Step&, const ExogenousReport& report) {
    if (echo_) {
        out_ << ">Enter: an exogenous program or noOp if none occurs.\n"
             << "    " << report.program.paper_text() << ".\n";
    }
    switch (report.outcome) {
        case ExogenousOutcome::None: break;
        case ExogenousOutcome::Irrelevant:
            out_ << "No recovery necessary. Proceeding with the next step of program.\n";
            break;
        case ExogenousOutcome::Recovered:
            out_ << "Start recovering...\n"
                 << "New program = " << report.next_program.paper_text() << '\n';
            if (!report.shortest) out_ << "(an undo plan: not necessarily the shortest)\n";
            break;
        case ExogenousOutcome::Unrecoverable: out_ << "Start recovering...\n"; break;
        case ExogenousOutcome::Impossible:
            out_ << "Refused: " << report.reason << "; the model is left as it was.\n";
            break;
    }
    flush(out_);
}

void TextTrace::on_end(const Outcome& outcome) {
    switch (outcome.status) {
        case Status::Completed:
            out_ << "Program completed after " << outcome.steps << " steps.\n";
            break;
        case Status::Stuck: out_ << "Stuck: " << outcome.message << ".\n"; break;
        case Status::Unrecoverable: out_ << "Unrecoverable: " << outcome.message << ".\n"; break;
        case Status::Stopped: out_ << "Stopped: " << outcome.message << ".\n"; break;
        case Status::Failed: out_ << "Error: " << outcome.message << '\n'; break;
        case Status::BudgetExhausted: out_ << "Out of budget: " << outcome.message << ".\n"; break;
        case Status::Running: break;
    }
    out_ << "Final situation: " << outcome.situation.to_string() << '\n';
    flush(out_);
}

void JsonlTrace::on_start(const Monitor& monitor) {
    json event{{"event", "start"}, {"domain", domain_name_}};
    const json options = detail::options_json(monitor.options());
    for (const auto& [name, value] : options.items()) {
        event[name] = value;
        if (name == "evaluator") event["program"] = monitor.initial_program().to_string();
    }
    event["domain_file"] = monitor.domain().file().string();
    if (!source_.empty()) event["exogenous_source"] = source_;
    event["situation_limit"] = situation_limit_;
    emit(out_, event);
}

void JsonlTrace::on_step(const Step& step) {
    auto [situation, earlier] = situation_json(step.situation, situation_limit_);
    json event{{"event", "step"},
               {"n", step.number},
               {"kind", step.kind == StepKind::Action ? "action" : "test"},
               {"action", step.action ? json(step.action->to_string()) : json(nullptr)},
               {"program", step.program.to_string()},
               {"situation", std::move(situation)}};
    if (earlier > 0) event["situation_earlier"] = earlier;
    emit(out_, event);
}

void JsonlTrace::on_action_failed(const Step& step, const ActionFailure& failure) {
    emit(out_, {{"event", "action_failed"},
                {"n", step.number},
                {"action", failure.action.to_string()},
                {"message", failure.message}});
}

void JsonlTrace::on_exogenous(const Step& step, const ExogenousReport& report) {
    json event{{"event", "exogenous"},
               {"n", step.number},
               {"program", report.program.to_string()},
               {"actions", strings(report.actions)},
               {"relevant", report.relevant()},
               {"outcome", to_string(report.outcome)}};
    if (!report.reason.empty()) event["reason"] = report.reason;
    emit(out_, event);
}

void JsonlTrace::on_recovery(const Step& step, const ExogenousReport& report) {
    emit(out_, {{"event", "recovery"},
                {"n", step.number},
                {"plan", strings(report.plan)},
                {"program", report.next_program.to_string()},
                {"shortest", report.shortest}});
}

void JsonlTrace::on_end(const Outcome& outcome) {
    emit(out_, {{"event", "end"},
                {"status", to_string(outcome.status)},
                {"situation", situation_json(outcome.situation, 0).first},
                {"steps", outcome.steps},
                {"message", outcome.message}});
}

}  // namespace golem
