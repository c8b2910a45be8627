// Where the host's TAM comes from: a KTX2 file (the public reader), or a small bake on the
// host's own device with the public GPU baker.
#pragma once

#include "hatch/bake/tam.hpp"
#include "hatch/device.hpp"

#include <string>

namespace host {

struct TamRequest {
    std::string path;    ///< a .ktx2 written by hatch; empty = bake
    uint32_t tones = 6;  ///< bake: tone columns
    uint32_t size = 128; ///< bake: finest level, a power of two
    uint32_t levels = 3; ///< bake: TAM levels
    uint32_t candidates = 32;
};

/// Reads a KTX2 file written by hatch. Throws InputError when it cannot.
hatch::bake::Tam loadTam(const std::string& path);

/// Bakes the small TAM `request` describes on the host's device, submitting to its queue
/// and waiting. An invalid spec throws InputError; a failed bake throws HostError.
hatch::bake::Tam bakeTam(const hatch::DeviceHandles& device, const TamRequest& request);

} // namespace host
