// Where exogenous programs come from: the interface the monitor asks
// after every step, and the sources golem provides.
#pragma once

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "golem/domain.hpp"
#include "golem/program.hpp"
#include "golem/situation.hpp"

namespace golem {

/// Tells the monitor, after each step, what happened in the world since
/// the last step, as one exogenous program (noOp for nothing).
class ExogenousSource {
public:
    virtual ~ExogenousSource() = default;
    /// Called once per monitor call, after step `step_number`, with the
    /// situation the robot believes it is in.
    virtual Program next(const Domain& domain, const Situation& situation, std::size_t step_number) = 0;
    /// True when the source shows the paper's prompt and the input
    /// itself (so a text trace need not echo it).
    virtual bool shows_input() const noexcept { return false; }
    /// Called by Monitor::request_stop(), from any thread: a next() that
    /// is waiting should return soon.
    virtual void interrupt() {}
};

/// Nothing ever happens: the default source.
class NoExogenous : public ExogenousSource {
public:
    Program next(const Domain& domain, const Situation&, std::size_t) override { return Program::no_op(domain); }
};

/// A fixed list of exogenous programs, one per monitor call; noOp once
/// the list is used up.
class ScriptedExogenous : public ExogenousSource {
public:
    explicit ScriptedExogenous(std::vector<Program> programs) : programs_(std::move(programs)) {}

    /// Reads an exogenous file: one program per line in program syntax;
    /// blank lines and lines starting with % or # are skipped; noOp is
    /// nothing.  Every line is read and checked now; throws
    /// ExogenousError naming the file and line of the first bad one.
    static ScriptedExogenous from_file(const Domain& domain, const std::filesystem::path& file);

    Program next(const Domain& domain, const Situation& situation, std::size_t step_number) override;
    const std::vector<Program>& programs() const noexcept { return programs_; }

private:
    std::vector<Program> programs_;
    std::size_t next_ = 0;
};

/// A thread-safe queue: any thread may push() what it saw happen at any
/// time; at each monitor call the monitor takes everything pushed since
/// the last call, in order, as one exogenous program.
///
/// With a handshake, the monitor call after step n waits until a sensor
/// says it has pushed everything that happened up to the end of step n
/// (step_reported(n)), or the handshake's timeout passes: reports then
/// never race with the monitor's call.  The sensor learns which step the
/// monitor waits for from wait_for_request().
class QueueExogenous : public ExogenousSource {
public:
    /// How long the monitor waits for a sensor's report.
    struct Handshake {
        double timeout_seconds = 1.0;
    };

    QueueExogenous();
    explicit QueueExogenous(Handshake handshake);
    ~QueueExogenous() override;
    QueueExogenous(const QueueExogenous&) = delete;
    QueueExogenous& operator=(const QueueExogenous&) = delete;

    /// Adds an exogenous program (of the monitor's domain).
    void push(Program program);
    /// Reads and adds an exogenous program.  A bad one is refused with an
    /// ExogenousError saying why, and nothing is added.
    void push(const Domain& domain, std::string_view text);
    /// How many programs wait for the next monitor call.
    std::size_t pending() const;

    /// With a handshake, the sensor's side: waits until the monitor asks
    /// for the report of a step it has not had yet, and returns that
    /// step's number; nothing after `timeout_seconds`, or once close()d.
    std::optional<std::size_t> wait_for_request(double timeout_seconds);
    /// Everything that happened up to the end of step `step_number` has
    /// been pushed.
    void step_reported(std::size_t step_number);
    /// Releases a sensor waiting in wait_for_request() for good (the run
    /// is over).
    void close();

    Program next(const Domain& domain, const Situation& situation, std::size_t step_number) override;
    void interrupt() override;

private:
    struct Pending;  // the programs pushed, under a lock
    std::unique_ptr<Pending> pending_;
};

/// The paper's interactive prompt on any stream pair: prints
/// ">Enter: an exogenous program or noOp if none occurs." and reads one
/// line (with or without a final full stop).  A line that is not an
/// exogenous program of the domain is refused with the reason and asked
/// for again; end of input means noOp.
class InteractiveExogenous : public ExogenousSource {
public:
    InteractiveExogenous(std::istream& in, std::ostream& out) : in_(in), out_(out) {}
    Program next(const Domain& domain, const Situation& situation, std::size_t step_number) override;
    bool shows_input() const noexcept override { return true; }

private:
    std::istream& in_;
    std::ostream& out_;
};

}  // namespace golem
