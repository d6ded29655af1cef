// Everything a golem application includes.
#pragma once

#include "golem/build.hpp"
#include "golem/diagnostics.hpp"
#include "golem/domain.hpp"
#include "golem/error.hpp"
#include "golem/adversary.hpp"
#include "golem/executor.hpp"
#include "golem/exogenous.hpp"
#include "golem/monitor.hpp"
#include "golem/observed_fluents.hpp"
#include "golem/observer.hpp"
#include "golem/program.hpp"
#include "golem/runtime.hpp"
#include "golem/situation.hpp"
#include "golem/step.hpp"
#include "golem/term.hpp"
#include "golem/trace.hpp"
