// golem serve: the monitor behind a JSON-lines protocol, on standard
// input and output or on a Unix domain socket (docs/serve.md).
#include "serve.hpp"

#include <nlohmann/json.hpp>

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>
#include <thread>

#include "golem/golem.hpp"
#include "input_files.hpp"
#include "interrupt.hpp"
#include "options_json.hpp"

namespace golem_cli {

namespace {

using json = nlohmann::ordered_json;

constexpr int kProtocol = 1;

/// Writes whole lines to a file descriptor, one writer at a time.
class LineWriter {
public:
    explicit LineWriter(int fd) : fd_(fd) {}
    /// Sends one line; false once the peer is gone.
    bool send(const std::string& line) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (broken_) return false;
        const std::string text = line + '\n';
        std::size_t done = 0;
        while (done < text.size()) {
            const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                broken_ = true;
                return false;
            }
            done += static_cast<std::size_t>(n);
        }
        return true;
    }
    bool send(const json& message) { return send(message.dump(-1, ' ', false, json::error_handler_t::replace)); }

private:
    int fd_;
    std::mutex mutex_;
    bool broken_ = false;
};

/// A stream buffer that hands each complete line to a LineWriter: the
/// JSONL trace's events go to the client as they are written.
class LineBuffer : public std::streambuf {
public:
    explicit LineBuffer(LineWriter& writer) : writer_(writer) {}

protected:
    int_type overflow(int_type c) override {
        if (c == traits_type::eof()) return traits_type::not_eof(c);
        if (c == '\n') {
            writer_.send(line_);
            line_.clear();
        } else {
            line_.push_back(static_cast<char>(c));
        }
        return c;
    }

private:
    LineWriter& writer_;
    std::string line_;
};

/// Reads lines from a file descriptor, each at most kMaxLineBytes.
class LineReader {
public:
    explicit LineReader(int fd) : fd_(fd) {}
    enum class Read { Line, TooLong, End };
    Read next(std::string& line) {
        line.clear();
        bool too_long = false;
        for (;;) {
            const auto newline = buffer_.find('\n');
            if (newline != std::string::npos) {
                if (!too_long) line = buffer_.substr(0, newline);
                buffer_.erase(0, newline + 1);
                return too_long ? Read::TooLong : Read::Line;
            }
            if (buffer_.size() > golem::detail::kMaxLineBytes) {
                too_long = true;
                buffer_.clear();
            }
            char chunk[4096];
            const ssize_t n = ::read(fd_, chunk, sizeof chunk);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                if (buffer_.empty() || too_long) return Read::End;
                line = buffer_;  // a last line without its newline
                buffer_.clear();
                return Read::Line;
            }
            buffer_.append(chunk, static_cast<std::size_t>(n));
        }
    }

private:
    int fd_;
    std::string buffer_;
};

/// A message's field of the given JSON type, or an error naming it.
template <typename T>
T field_of(const json& message, const char* name, const char* what) {
    const auto it = message.find(name);
    if (it == message.end()) throw golem::UsageError(std::string("the message needs a field \"") + name + "\" (" + what + ")");
    try {
        return it->get<T>();
    } catch (const json::exception&) {
        throw golem::UsageError(std::string("the field \"") + name + "\" must be " + what);
    }
}

/// One client's session: its runs, one at a time.
class Session {
public:
    Session(int in_fd, int out_fd) : reader_(in_fd), writer_(out_fd) {}
    ~Session() { end_run(); }

    void serve() {
        writer_.send(json{{"type", "hello"}, {"protocol", kProtocol}, {"server", "golem"}});
        std::string line;
        std::size_t number = 0;
        for (;;) {
            const LineReader::Read read = reader_.next(line);
            if (read == LineReader::Read::End) break;
            ++number;
            if (read == LineReader::Read::TooLong) {
                error(number, "the line is longer than " + std::to_string(golem::detail::kMaxLineBytes >> 20) + " MiB");
                continue;
            }
            if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
            try {
                if (golem::detail::json_too_deep(line))
                    throw golem::UsageError("the message nests deeper than " +
                                            std::to_string(golem::detail::kMaxJsonNesting) + " levels");
                json message;
                try {
                    message = json::parse(line);
                } catch (const json::exception& e) {
                    throw golem::UsageError(std::string("not a JSON message: ") + e.what());
                }
                if (!message.is_object()) throw golem::UsageError("a message is a JSON object");
                handle(message);
            } catch (const golem::Error& e) {
                error(number, e.what());
            } catch (const std::exception& e) {
                error(number, std::string("internal error: ") + e.what());
            }
        }
        end_run();  // the client is gone: stop what it started
    }

private:
    void error(std::size_t line, const std::string& message) {
        writer_.send(json{{"type", "error"}, {"line", line}, {"message", message}});
    }

    void handle(const json& message) {
        const std::string type = field_of<std::string>(message, "type", "a string naming the message");
        if (type == "load") return load(message);
        if (type == "exogenous") return exogenous(message);
        if (type == "reported") return reported(message);
        if (type == "done" || type == "failed" || type == "aborted" || type == "running") return answer(type, message);
        if (type == "stop") return stop();
        throw golem::UsageError("unknown message type \"" + type + "\"");
    }

    bool running() const { return run_ && !finished_.load(); }

    void load(const json& message) {
        if (running()) throw golem::UsageError("a run is in progress: stop it, or wait for it to finish");
        end_run();
        const std::string domain_file = field_of<std::string>(message, "domain", "the path of a domain file");
        const bool trusted = message.value("trusted_domain", false);
        const bool handshake = message.value("handshake", false);
        const json options_field = message.value("options", json::object());
        if (!options_field.is_object()) throw golem::UsageError("the field \"options\" must be an object");
        const golem::MonitorOptions options =
            golem::detail::options_from_json(nlohmann::json::parse(options_field.dump()), {}, "options");
        const auto domain = golem::Domain::load(domain_file, golem::LoadOptions{trusted});
        const auto program_field = message.find("program");
        golem::Program program = domain.default_program().value_or(golem::Program::no_op(domain));
        if (program_field != message.end()) {
            if (!program_field->is_string()) throw golem::UsageError("the field \"program\" must be a string");
            program = golem::Program::parse(domain, program_field->get<std::string>());
        } else if (!domain.default_program()) {
            throw golem::UsageError("the domain has no default_program/1: give a program");
        }
        auto run = std::make_unique<Run>(domain, program, options, handshake, writer_);
        run_ = std::move(run);
        finished_.store(false);
        writer_.send(json{{"type", "loaded"}, {"domain", domain.file().string()}, {"program", program.to_string()},
                          {"handshake", handshake}});
        run_->start(*this);
    }

    void exogenous(const json& message) {
        if (!run_) throw golem::UsageError("no run: load a domain first");
        run_->queue->push(run_->domain, field_of<std::string>(message, "program", "an exogenous program, as text"));
    }

    void reported(const json& message) {
        if (!run_) throw golem::UsageError("no run: load a domain first");
        run_->queue->step_reported(field_of<std::size_t>(message, "n", "a step number"));
    }

    void answer(const std::string& type, const json& message) {
        if (!run_) throw golem::UsageError("no run: load a domain first");
        const auto n = field_of<std::size_t>(message, "n", "the step number of the action");
        std::shared_ptr<golem::ActionRun> action;
        {
            std::lock_guard<std::mutex> lock(run_->mutex);
            if (!run_->action || run_->action_step != n)
                throw golem::UsageError("no action of step " + std::to_string(n) + " is waiting for an answer");
            action = run_->action;
        }
        if (type == "running") return;  // acknowledged; done or failed follows
        const std::string why = message.value("message", "");
        if (type == "done") {
            action->succeed();
        } else if (type == "aborted") {
            action->abort(why);
        } else {
            std::optional<golem::Program> instead;
            const auto it = message.find("instead");
            if (it != message.end()) {
                if (!it->is_string()) throw golem::UsageError("the field \"instead\" must be an exogenous program, as text");
                instead = golem::Program::parse_exogenous(run_->domain, it->get<std::string>());
            }
            action->fail(why, std::move(instead));
        }
    }

    void stop() {
        if (!running()) throw golem::UsageError("no run is in progress");
        run_->monitor.request_stop("stopped by the client");
    }

    /// One monitored run and the threads that serve it.
    struct Run {
        Run(const golem::Domain& d, const golem::Program& program, const golem::MonitorOptions& options, bool handshake,
            LineWriter& writer)
            : domain(d),
              monitor(program, options),
              queue(handshake ? std::make_shared<golem::QueueExogenous>(golem::QueueExogenous::Handshake{1e9})
                              : std::make_shared<golem::QueueExogenous>()),
              handshake(handshake),
              buffer(writer),
              trace_stream(&buffer),
              writer(writer) {}

        void start(Session& session) {
            monitor.set_exogenous_source(queue);
            monitor.add_observer(std::make_shared<golem::JsonlTrace>(trace_stream, domain.file().string()));
            monitor.on_any_action([this](const golem::ActionCall& call, std::shared_ptr<golem::ActionRun> run) {
                {
                    std::lock_guard<std::mutex> lock(mutex);
                    action = run;
                    action_step = call.step;
                }
                json args = json::array();
                for (const auto& arg : call.args) args.push_back(arg.to_string());
                writer.send(json{{"type", "action"},
                                 {"n", call.step},
                                 {"action", call.action.to_string()},
                                 {"name", call.name},
                                 {"args", args}});
            });
            if (handshake)
                reporter = std::thread([this] {
                    while (const auto step = queue->wait_for_request(1e9))
                        writer.send(json{{"type", "report"}, {"n", *step}});
                });
            stepper = std::thread([this, &session] {
                // SIGINT or SIGTERM during a run stops it, its trace
                // finished, and then ends the server (status 130).
                const StopOnSignal signals(monitor);
                try {
                    monitor.run();
                } catch (const golem::Error& e) {  // the run ended Failed; say why it threw
                    writer.send(json{{"type", "error"}, {"message", e.what()}});
                }
                const golem::Outcome outcome = monitor.outcome();
                {
                    std::lock_guard<std::mutex> lock(mutex);
                    action.reset();
                }
                writer.send(json{{"type", "finished"},
                                 {"status", golem::to_string(outcome.status)},
                                 {"steps", outcome.steps},
                                 {"message", outcome.message}});
                if (signals.signalled()) ::_exit(kInterrupted);  // every line is written (write(2), unbuffered)
                session.finished_.store(true);
            });
        }

        ~Run() {
            monitor.request_stop("the client went away");
            if (stepper.joinable()) stepper.join();
            queue->close();
            if (reporter.joinable()) reporter.join();
        }

        golem::Domain domain;
        golem::Monitor monitor;
        std::shared_ptr<golem::QueueExogenous> queue;
        bool handshake;
        LineBuffer buffer;
        std::ostream trace_stream;
        LineWriter& writer;
        std::mutex mutex;  // guards action and action_step
        std::shared_ptr<golem::ActionRun> action;
        std::size_t action_step = 0;
        std::thread stepper;
        std::thread reporter;
    };

    void end_run() { run_.reset(); }

    LineReader reader_;
    LineWriter writer_;
    std::unique_ptr<Run> run_;
    std::atomic<bool> finished_{true};
};

/// Serves clients on a Unix domain socket, one at a time: a second
/// client is told so and closed.
int serve_socket(const std::string& path) {
    // The socket is bound and listening under a temporary name and then
    // renamed, so that PATH exists only once a client can connect: a client
    // that waits for the file and connects is never refused.
    const std::string listening_path = path + "." + std::to_string(::getpid()) + ".new";
    if (listening_path.size() >= sizeof(sockaddr_un{}.sun_path))
        throw golem::Error(path + ": the socket path is too long");
    const int listener = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (listener < 0) throw golem::Error(std::string("cannot make a socket: ") + std::strerror(errno));
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, listening_path.c_str(), sizeof address.sun_path - 1);
    ::unlink(listening_path.c_str());
    if (::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(listener, 4) != 0 ||
        ::rename(listening_path.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        ::close(listener);
        ::unlink(listening_path.c_str());
        throw golem::Error(path + ": cannot listen on the socket (" + why + ")");
    }
    std::cerr << "golem serve: listening on " << path << std::endl;
    std::atomic<bool> busy{false};
    std::thread session_thread;
    for (;;) {
        const int client = ::accept4(listener, nullptr, nullptr, SOCK_CLOEXEC);
        if (client < 0) {
            if (errno == EINTR) continue;
            break;
        }
        if (busy.load()) {
            LineWriter(client).send(json{{"type", "error"},
                                         {"message", "busy: this server serves one client at a time, and one is connected"}});
            ::close(client);
            continue;
        }
        if (session_thread.joinable()) session_thread.join();
        busy.store(true);
        session_thread = std::thread([client, &busy] {
            {
                Session session(client, client);
                session.serve();
            }
            ::close(client);
            busy.store(false);
        });
    }
    if (session_thread.joinable()) session_thread.join();
    ::close(listener);
    return kCompleted;
}

}  // namespace

int serve(const ServeOptions& options) {
    if (!options.socket.empty()) return serve_socket(options.socket);
    Session session(STDIN_FILENO, STDOUT_FILENO);
    session.serve();
    return kCompleted;
}

}  // namespace golem_cli
