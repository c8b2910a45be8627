// CliFailure: why hatch-bake stops early, with the exit code that goes with it.
#pragma once

#include "hatch/samples/failure.hpp"

namespace hatch::cli {

/// Exit codes of hatch-bake: 1 for no device, bake or write failure; 2 for bad flags, spec,
/// stroke image or output path.
using samples::kExitBadInput;
using samples::kExitOk;
using samples::kExitRuntimeError;

/// The message is one line, without the "hatch-bake: error: " prefix.
using CliFailure = samples::Failure;

using samples::badInput;
using samples::quoted;
using samples::runtimeError;

} // namespace hatch::cli
