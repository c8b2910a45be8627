// Library version.
#pragma once

#define HATCH_VERSION_MAJOR 0
#define HATCH_VERSION_MINOR 2
#define HATCH_VERSION_PATCH 0
/// Packed as major * 10000 + minor * 100 + patch.
#define HATCH_VERSION                                                                              \
    (HATCH_VERSION_MAJOR * 10000 + HATCH_VERSION_MINOR * 100 + HATCH_VERSION_PATCH)

namespace hatch {

/// The version of the library that was linked (may differ from the header's macros).
int version();
/// "major.minor.patch"
const char* versionString();

} // namespace hatch
