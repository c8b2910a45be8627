// runEngine: the whole host engine run, from instance creation to the pixels of the last
// frame (main writes them once validation has had its say on the teardown too).
#pragma once

#include "cli_options.hpp"
#include "validation_log.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace host {

struct RunSummary {
    std::string device;
    std::string colorFormat;
    std::string depthFormat;
    std::string tam; ///< "baked 6 tones, 128 px" or the file's path
    uint32_t frames = 0;
    std::vector<uint8_t> rgb; ///< the last frame, 8-bit RGB, row-major from the top
};

/// Throws HostError or InputError. Every Vulkan object it made is destroyed on return or
/// throw, in order, after the GPU has finished with it.
RunSummary runEngine(const Options& options, ValidationLog& validation);

} // namespace host
