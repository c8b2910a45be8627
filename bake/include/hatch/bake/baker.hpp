// The two TAM bakers: the GPU baker (Vulkan compute) and the CPU reference baker. Both run
// the same algorithm on the same random stream in integer arithmetic, so on any device the
// GPU bake equals the CPU bake texel for texel and stroke for stroke.
#pragma once

#include "hatch/bake/stroke_profile.hpp"
#include "hatch/bake/tam.hpp"
#include "hatch/result.hpp"

#include <functional>

namespace hatch::bake {

struct BakeProgress {
    uint32_t cellsDone = 0;
    uint32_t cellsTotal = 0;
    uint32_t strokes = 0;
    double fraction = 0; ///< 0…1, estimated share of the work done
};
using ProgressCallback = std::function<void(const BakeProgress&)>;

/// Bakes with the plain C++ reference implementation. `profile` is the stroke profile to use
/// (resolve spec.strokeImage with resolveProfile first). Fails only on an invalid spec.
Result<Tam> bakeCpu(const TamSpec& spec, const StrokeProfile& profile,
                    const ProgressCallback& progress = {});

/// The profile a spec asks for: the built-in pen, uniform dots for stippling, or the image
/// named by spec.strokeImage.
Result<StrokeProfile> resolveProfile(const TamSpec& spec);

} // namespace hatch::bake
