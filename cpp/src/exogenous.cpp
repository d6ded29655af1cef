#include "golem/exogenous.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>

#include <fstream>
#include <istream>
#include <ostream>
#include <string>

#include "golem/error.hpp"
#include "input_files.hpp"

namespace golem {

namespace {

std::string trimmed(const std::string& line) {
    const auto first = line.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return {};
    const auto last = line.find_last_not_of(" \t\r\n");
    return line.substr(first, last - first + 1);
}

bool is_comment_or_blank(const std::string& text) { return text.empty() || text[0] == '%' || text[0] == '#'; }

}  // namespace

ScriptedExogenous ScriptedExogenous::from_file(const Domain& domain, const std::filesystem::path& file) {
    if (const auto problem = detail::input_file_problem(file))
        throw ExogenousError(file.string(), 0, "the exogenous file " + *problem);
    std::ifstream in(file);
    if (!in) throw ExogenousError(file.string(), 0, "cannot read the exogenous file");
    std::vector<Program> programs;
    std::string line;
    std::size_t number = 0;
    for (;;) {
        const detail::LineRead read = detail::read_bounded_line(in, line);
        if (read == detail::LineRead::End) break;
        ++number;
        if (read == detail::LineRead::TooLong)
            throw ExogenousError(file.string(), number,
                                 "the line is longer than " + std::to_string(detail::kMaxLineBytes >> 20) + " MiB");
        const std::string text = trimmed(line);
        if (is_comment_or_blank(text)) continue;
        try {
            programs.push_back(Program::parse_exogenous(domain, text));
        } catch (const ExogenousError& e) {
            throw ExogenousError(file.string(), number, e.what());
        }
    }
    if (in.bad()) throw ExogenousError(file.string(), number, "error while reading the exogenous file");
    return ScriptedExogenous(std::move(programs));
}

Program ScriptedExogenous::next(const Domain& domain, const Situation&, std::size_t) {
    if (next_ >= programs_.size()) return Program::no_op(domain);
    return programs_[next_++];
}

struct QueueExogenous::Pending {
    mutable std::mutex mutex;
    std::condition_variable changed;
    std::vector<Program> programs;
    std::optional<Handshake> handshake;
    std::size_t requested = 0;  // the step whose report the monitor waits for (0: none yet)
    std::size_t answered = 0;   // the last request wait_for_request() returned
    std::size_t reported = 0;   // the last step the sensor reported
    bool interrupted = false;   // request_stop(): the waiting next() returns
    bool closed = false;
};

QueueExogenous::QueueExogenous() : pending_(std::make_unique<Pending>()) {}
QueueExogenous::QueueExogenous(Handshake handshake) : pending_(std::make_unique<Pending>()) {
    if (!(handshake.timeout_seconds > 0 && handshake.timeout_seconds <= 1e9))
        throw UsageError("a handshake's timeout must be a number of seconds above 0, at most 1e9");
    pending_->handshake = handshake;
}
QueueExogenous::~QueueExogenous() = default;

void QueueExogenous::push(Program program) {
    std::lock_guard<std::mutex> lock(pending_->mutex);
    pending_->programs.push_back(std::move(program));
}

void QueueExogenous::push(const Domain& domain, std::string_view text) {
    push(Program::parse_exogenous(domain, text));  // parsed before the lock: a bad entry adds nothing
}

std::size_t QueueExogenous::pending() const {
    std::lock_guard<std::mutex> lock(pending_->mutex);
    return pending_->programs.size();
}

Program QueueExogenous::next(const Domain& domain, const Situation&, std::size_t step_number) {
    std::vector<Program> taken;
    {
        std::unique_lock<std::mutex> lock(pending_->mutex);
        if (pending_->handshake) {
            pending_->requested = step_number;
            pending_->changed.notify_all();
            const auto timeout = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                std::chrono::duration<double>(pending_->handshake->timeout_seconds));
            pending_->changed.wait_for(lock, timeout, [&] {
                return pending_->reported >= step_number || pending_->interrupted;
            });
            pending_->interrupted = false;  // one stop request wakes one wait
        }
        taken.swap(pending_->programs);
    }
    return Program::sequence(domain, taken);
}

std::optional<std::size_t> QueueExogenous::wait_for_request(double timeout_seconds) {
    std::unique_lock<std::mutex> lock(pending_->mutex);
    const auto timeout = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(std::max(0.0, std::min(timeout_seconds, 1e9))));
    const bool asked = pending_->changed.wait_for(lock, timeout, [&] {
        return pending_->closed || pending_->requested > pending_->answered;
    });
    if (!asked || pending_->closed) return std::nullopt;
    pending_->answered = pending_->requested;
    return pending_->requested;
}

void QueueExogenous::step_reported(std::size_t step_number) {
    {
        std::lock_guard<std::mutex> lock(pending_->mutex);
        pending_->reported = std::max(pending_->reported, step_number);
    }
    pending_->changed.notify_all();
}

void QueueExogenous::close() {
    {
        std::lock_guard<std::mutex> lock(pending_->mutex);
        pending_->closed = true;
    }
    pending_->changed.notify_all();
}

void QueueExogenous::interrupt() {
    {
        std::lock_guard<std::mutex> lock(pending_->mutex);
        pending_->interrupted = true;
    }
    pending_->changed.notify_all();
}

Program InteractiveExogenous::next(const Domain& domain, const Situation& situation, std::size_t) {
    for (;;) {
        out_ << ">Enter: an exogenous program or noOp if none occurs." << std::endl;
        std::string line;
        const detail::LineRead read = detail::read_bounded_line(in_, line);
        if (read == detail::LineRead::End) return Program::no_op(domain);
        if (read == detail::LineRead::TooLong) {
            out_ << "Refused: the line is longer than " << (detail::kMaxLineBytes >> 20) << " MiB" << std::endl;
            while (detail::read_bounded_line(in_, line) == detail::LineRead::TooLong) {
            }
            continue;
        }
        const std::string text = trimmed(line);
        if (text.empty()) continue;
        try {
            Program program = Program::parse_exogenous(domain, text);
            // a program that could not have happened here is asked for again, as a bad line is
            if (const auto why = situation.why_impossible(program)) {
                out_ << "Refused: " << *why << "; the model is left as it was. What did happen?" << std::endl;
                continue;
            }
            return program;
        } catch (const ExogenousError& e) {
            out_ << "Refused: " << e.what() << std::endl;
        }
    }
}

}  // namespace golem
