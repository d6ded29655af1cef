#include "golem/verifier.hpp"

#include "golem/error.hpp"
#include "native/store.hpp"
#include "prolog.hpp"

namespace golem {

namespace {

/// The Prolog name of a property (golem_verify:verify/4).
const char* prolog_name(Property property) {
    return property == Property::EvenStronger ? "even_stronger" : to_string(property);
}

std::size_t count_of(term_t report, const char* key) {
    int64_t value = 0;
    if (!PL_get_int64(detail::field(report, key), &value) || value < 0) return 0;
    return static_cast<std::size_t>(value);
}

}  // namespace

Verification verify(const Program& program, const VerifyOptions& options) {
    if (options.monitor.evaluator != Evaluator::Native)
        throw UsageError("golem verify identifies worlds in the native store: it needs the native evaluator");
    if (!(options.seconds >= 0 && options.seconds <= MonitorOptions::kMaxSeconds))
        throw UsageError("the verification's seconds must be a number from 0 to 1e9");
    if (options.threads == 0 || options.threads > 256)
        throw UsageError("the verification's threads must be from 1 to 256");
    const Term context = detail::monitor_context(program.domain(), options.monitor);
    using detail::In;
    const native::ProgressScope progress([&options](const SearchProgress& p) {
        if (options.on_progress) options.on_progress(p);
    });
    const detail::Call verified(
        "golem_verify",
        {program.term(),
         In::options({{"property", In::atom(prolog_name(options.property))},
                      {"post", In::text(options.post.value_or(""))},
                      {"pre", In::text(options.pre.value_or(""))},
                      {"exo_actions", In::text(options.exo_actions.value_or(""))},
                      {"disturbances", In::integer(static_cast<long long>(options.disturbances))},
                      {"exo_length", In::integer(static_cast<long long>(options.exo_length))},
                      {"max_steps", In::integer(static_cast<long long>(options.max_steps))},
                      {"max_configurations", In::integer(static_cast<long long>(options.max_configurations))},
                      {"seconds", In::real(options.seconds)},
                      {"threads", In::integer(static_cast<long long>(options.threads))}}),
         context});
    const term_t report = verified.out();
    Verification v;
    const std::string answer = detail::atom_of(detail::field(report, "answer"));
    v.verdict = answer == "holds" ? Verdict::Holds : answer == "fails" ? Verdict::Fails : Verdict::Unknown;
    v.message = detail::text_of(detail::field(report, "message"));
    v.counts = VerifyCounts{count_of(report, "configurations"),
                            count_of(report, "disturbances"),
                            count_of(report, "worlds"),
                            count_of(report, "final"),
                            count_of(report, "stuck"),
                            count_of(report, "unrecoverable"),
                            count_of(report, "cut"),
                            count_of(report, "depth")};
    detail::for_each_element(detail::field(report, "exogenous"),
                             [&v](term_t text) { v.exogenous.push_back(detail::text_of(text)); });
    v.step = count_of(report, "step");
    const std::string budget = detail::atom_of(detail::field(report, "budget"));
    if (budget != "none") v.budget = budget;
    return v;
}

}  // namespace golem
