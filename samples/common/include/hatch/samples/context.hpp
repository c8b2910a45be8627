// createContext: the headless Vulkan context of a sample program.
#pragma once

#include "hatch/context.hpp"

#include <string>

namespace hatch::samples {

/// The context on `device` (ContextOptions::device), with the validation layers if asked.
/// Prints nothing: the programs report the device on stdout at the end.
Result<HeadlessContext> createContext(const std::string& device, bool validation);

} // namespace hatch::samples
