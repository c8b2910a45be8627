// posedJoints: the skeleton's global transforms at the time, then the part's palette.
#include "draw_pose.hpp"

namespace hatch::render_cli {

std::vector<float> posedJoints(const DrawPose& pose, double seconds) {
    if (!pose.skeleton)
        return {};
    const std::vector<assets::Matrix4> globals =
        assets::nodeGlobals(*pose.skeleton, pose.clip, pose.startSeconds + seconds);
    return assets::jointPalette(pose.joints, globals);
}

} // namespace hatch::render_cli
