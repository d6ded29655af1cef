#include "golem/trace.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <ostream>
#include <set>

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

/// Who did the last `listed` actions of the situation, oldest first;
/// "unknown" for actions done before the run began (a monitor started in
/// a situation other than s0).
json listed_actors(const std::vector<const char*>& actors, std::size_t listed) {
    json list = json::array();
    for (std::size_t i = actors.size(); i < listed; ++i) list.push_back("unknown");
    for (std::size_t i = actors.size() - std::min(listed, actors.size()); i < actors.size(); ++i) list.push_back(actors[i]);
    return list;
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

/// What changed between two worlds: the atoms added and removed, each in
/// the order its world lists them.
struct Changes {
    std::vector<std::string> added, removed;
};

Changes changes(const std::vector<std::string>& before, const std::vector<std::string>& after) {
    const std::set<std::string> was(before.begin(), before.end()), is(after.begin(), after.end());
    Changes c;
    for (const auto& atom : after)
        if (was.count(atom) == 0) c.added.push_back(atom);
    for (const auto& atom : before)
        if (is.count(atom) == 0) c.removed.push_back(atom);
    return c;
}

/// Who did a step's action: a recovery while its plan's actions come in
/// order (the plan is taken off as they do), else the robot's program.
const char* actor(const Step& step, std::vector<Term>& plan_ahead) {
    if (!step.action) return "robot";
    if (!plan_ahead.empty() && plan_ahead.front() == *step.action) {
        plan_ahead.erase(plan_ahead.begin());
        return "recovery";
    }
    plan_ahead.clear();
    return "robot";
}

std::string joined(const std::vector<std::string>& texts, const char* separator) {
    std::string out;
    for (const auto& t : texts) out += (out.empty() ? "" : separator) + t;
    return out;
}

std::vector<std::string> texts_of(const std::vector<Term>& terms) {
    std::vector<std::string> out;
    for (const auto& t : terms) out.push_back(t.to_string());
    return out;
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
    plan_ahead_.clear();
    const json options = detail::options_json(monitor.options());
    for (const auto& [name, value] : options.items()) {
        event[name] = value;
        if (name == "evaluator") event["program"] = monitor.initial_program().to_string();
    }
    event["domain_file"] = monitor.domain().file().string();
    if (!source_.empty()) event["exogenous_source"] = source_;
    event["situation_limit"] = situation_limit_;
    actors_.clear();
    if (world_) {
        last_world_ = monitor.situation().world();
        event["world"] = last_world_;
        event["drawings"] = monitor.domain().drawings();
    }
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
    if (world_) {
        const char* by = actor(step, plan_ahead_);
        event["by"] = by;
        if (step.action) actors_.push_back(by);
        event["situation_by"] = listed_actors(actors_, event["situation"].size());
        const std::vector<std::string> now = step.situation.world();
        const Changes c = changes(last_world_, now);
        event["added"] = c.added;
        event["removed"] = c.removed;
        last_world_ = now;
    }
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
    if (world_) {
        // after the step's changes: where the disturbance (or a failed
        // action) left the world
        const std::vector<std::string> now = report.next_situation.world();
        const Changes c = changes(last_world_, now);
        event["added"] = c.added;
        event["removed"] = c.removed;
        last_world_ = now;
        actors_.insert(actors_.end(), report.actions.size(), "world");
        if (report.outcome == ExogenousOutcome::Recovered) plan_ahead_ = report.plan;
    }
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
    json event{{"event", "end"},
               {"status", to_string(outcome.status)},
               {"situation", situation_json(outcome.situation, 0).first},
               {"steps", outcome.steps},
               {"message", outcome.message}};
    if (world_) {
        event["situation_by"] = listed_actors(actors_, event["situation"].size());
        event["world"] = outcome.situation.world();
    }
    emit(out_, event);
}

void StepsTrace::on_start(const Monitor& monitor) {
    last_world_ = monitor.situation().world();
    plan_ahead_.clear();
    disturbances_ = 0;
    plans_.clear();
    if (summary_only_) return;
    out_ << "program: " << monitor.initial_program().paper_text() << " (" << to_string(monitor.options().mode)
         << ")\nworld at the start: " << joined(last_world_, " ") << '\n';
    flush(out_);
}

void StepsTrace::on_step(const Step& step) {
    const char* by = actor(step, plan_ahead_);
    const std::vector<std::string> now = step.situation.world();
    const Changes c = changes(last_world_, now);
    last_world_ = now;
    if (summary_only_) return;
    out_ << "step " << step.number << " (" << by << "): " << (step.action ? step.action->to_string() : "test") << '\n';
    if (!c.added.empty()) out_ << "    + " << joined(c.added, " ") << '\n';
    if (!c.removed.empty()) out_ << "    - " << joined(c.removed, " ") << '\n';
    flush(out_);
}

void StepsTrace::on_action_failed(const Step&, const ActionFailure& failure) {
    if (summary_only_) return;
    out_ << "  the world did not do " << failure.action.to_string()
         << (failure.message.empty() ? "" : ": " + failure.message) << '\n';
    flush(out_);
}

void StepsTrace::on_exogenous(const Step&, const ExogenousReport& report) {
    if (!report.program.is_no_op()) ++disturbances_;
    const std::vector<std::string> now = report.next_situation.world();
    const Changes c = changes(last_world_, now);
    last_world_ = now;
    if (report.outcome == ExogenousOutcome::Recovered) {
        plan_ahead_ = report.plan;
        plans_.push_back(report.plan);
    }
    if (summary_only_) return;
    if (!report.actions.empty()) out_ << "  world: " << joined(texts_of(report.actions), ", ") << '\n';
    if (!c.added.empty()) out_ << "    + " << joined(c.added, " ") << '\n';
    if (!c.removed.empty()) out_ << "    - " << joined(c.removed, " ") << '\n';
    switch (report.outcome) {
        case ExogenousOutcome::None: break;
        case ExogenousOutcome::Irrelevant: out_ << "  irrelevant: the program can still finish\n"; break;
        case ExogenousOutcome::Recovered:
            out_ << "  relevant: recovery " << joined(texts_of(report.plan), " : ")
                 << (report.shortest ? "" : " (an undo plan)") << '\n';
            break;
        case ExogenousOutcome::Unrecoverable: out_ << "  relevant, and " << report.reason << '\n'; break;
        case ExogenousOutcome::Impossible: out_ << "  refused: " << report.reason << '\n'; break;
    }
    flush(out_);
}

void StepsTrace::on_end(const Outcome& outcome) {
    out_ << to_string(outcome.status) << " after " << outcome.steps << " steps";
    if (outcome.status != Status::Completed) out_ << ": " << outcome.message;
    out_ << "\n" << disturbances_ << (disturbances_ == 1 ? " disturbance, " : " disturbances, ") << plans_.size()
         << (plans_.size() == 1 ? " recovery" : " recoveries");
    for (std::size_t i = 0; i < plans_.size(); ++i)
        out_ << (i == 0 ? ": " : "; ") << joined(texts_of(plans_[i]), " : ");
    out_ << "\nworld at the end: " << joined(outcome.situation.world(), " ") << '\n';
    // as the domain's drawing/1 shows it (for blocks: the towers)
    const detail::Call drawn("golem_drawing_texts",
                             {detail::Access::term(outcome.situation), detail::Access::context(outcome.situation)});
    detail::for_each_element(drawn.out(), [&](term_t text) { out_ << detail::text_of(text) << '\n'; });
    flush(out_);
}

}  // namespace golem
