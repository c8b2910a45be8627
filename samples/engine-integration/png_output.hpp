// The host's post step on the CPU: the read-back frame written as an 8-bit RGB PNG with
// OpenImageIO.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace host {

/// `rgb` is width × height × 3 bytes, row-major from the top. Throws HostError.
void writePng(const std::string& path, uint32_t width, uint32_t height,
              const std::vector<uint8_t>& rgb);

} // namespace host
