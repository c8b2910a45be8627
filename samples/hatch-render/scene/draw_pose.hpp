// DrawPose: what poses a skinned mesh of the scene frame by frame (its model's skeleton, its
// joints and the clip it plays), and the joint palette it gives at a time.
#pragma once

#include "hatch/assets/skeleton.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace hatch::render_cli {

struct DrawPose {
    std::shared_ptr<const assets::Skeleton> skeleton; ///< shared by the parts of one model
    std::vector<assets::Joint> joints;                ///< the part's, in skin order
    std::optional<size_t> clip;                       ///< into skeleton->animations; none: rest
    double startSeconds = 0;                          ///< the clip's time at frame 0
};

/// The palette (DrawItem::joints) `seconds` after frame 0: the clip sampled at
/// startSeconds + seconds (wrapping), or the rest pose without a clip.
std::vector<float> posedJoints(const DrawPose& pose, double seconds);

} // namespace hatch::render_cli
