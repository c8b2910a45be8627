// RenderFailure: why hatch-render stops early, with the exit code that goes with it.
#pragma once

#include "hatch/samples/failure.hpp"

namespace hatch::render_cli {

/// Exit codes of hatch-render: 1 for no device, bake, render, validation or write failure; 2
/// for bad flags, values, --tam file or output path.
using samples::kExitBadInput;
using samples::kExitOk;
using samples::kExitRuntimeError;

/// The message is one line, without the "hatch-render: error: " prefix.
using RenderFailure = samples::Failure;

using samples::badInput;
using samples::quoted;
using samples::runtimeError;

} // namespace hatch::render_cli
