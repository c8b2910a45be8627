// How the renderer's upload helpers reach the queue: a function that records `record` into a
// one-shot command buffer, submits it and waits.
#pragma once

#include "hatch/result.hpp"

#include "hatch/device.hpp" // Vulkan types

#include <functional>

namespace hatch::detail {

using SubmitOnce = std::function<Result<void>(const std::function<void(VkCommandBuffer)>&)>;

} // namespace hatch::detail
