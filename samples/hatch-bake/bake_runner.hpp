// runBake: the bake itself, on the CPU reference baker or on a Vulkan device.
#pragma once

#include "cli_failure.hpp"
#include "cli_options.hpp"

#include "hatch/bake/baker.hpp"

#include <variant>

namespace hatch::cli {

/// Bakes options.spec with `profile`. With --validation, any validation error fails the bake.
std::variant<bake::Tam, CliFailure> runBake(const CliOptions& options,
                                            const bake::StrokeProfile& profile,
                                            const bake::ProgressCallback& progress);

} // namespace hatch::cli
