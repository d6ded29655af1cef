// golem serve: the monitor for clients in any language, over JSON lines
// (docs/serve.md).
#pragma once

#include <string>

#include "options.hpp"

namespace golem_cli {

struct ServeOptions {
    std::string socket;  ///< a Unix domain socket path; empty: standard input and output
};

/// Serves until the input ends (standard input) or for good (a socket).
int serve(const ServeOptions& options);

}  // namespace golem_cli
