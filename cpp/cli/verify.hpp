// golem verify: Section 6's correctness properties within bounds, with a
// counterexample that golem run --exo replays (docs/design.md, "golem
// verify").
#pragma once

#include <string>

#include "golem/verifier.hpp"
#include "options.hpp"

namespace golem_cli {

struct VerifyCliOptions {
    std::string property = "strong";
    golem::VerifyOptions bounds;  ///< all but the property and the monitor
    std::string counterexample;   ///< PREFIX: write PREFIX.exo and PREFIX.jsonl when it fails
    bool json = false;            ///< the answer as one JSON line
};

/// Exit status 0 (holds), 1 (fails) or 3 (unknown); throws golem::Error
/// for bad input.
int verify(const RunOptions& run, const VerifyCliOptions& options);

}  // namespace golem_cli
