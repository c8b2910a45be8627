#include "scene_poser.hpp"

#include "draw_pose.hpp"

#include <algorithm>
#include <cmath>

namespace hatch::viewer {

namespace {

using Mat4 = std::array<float, 16>; // column-major: element (row r, column c) at c * 4 + r

Mat4 multiply(const Mat4& a, const Mat4& b) {
    Mat4 m{};
    for (size_t c = 0; c < 4; ++c)
        for (size_t r = 0; r < 4; ++r)
            for (size_t k = 0; k < 4; ++k)
                m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
    return m;
}

/// The inverse of an affine matrix (last row 0 0 0 1) with an invertible 3×3 part.
Mat4 inverseAffine(const Mat4& m) {
    const auto at = [&](size_t r, size_t c) { return double(m[c * 4 + r]); };
    const double det = at(0, 0) * (at(1, 1) * at(2, 2) - at(1, 2) * at(2, 1)) -
                       at(0, 1) * (at(1, 0) * at(2, 2) - at(1, 2) * at(2, 0)) +
                       at(0, 2) * (at(1, 0) * at(2, 1) - at(1, 1) * at(2, 0));
    Mat4 inverse{};
    inverse[15] = 1;
    if (det == 0)
        return inverse;
    for (size_t r = 0; r < 3; ++r)
        for (size_t c = 0; c < 3; ++c) {
            // The cofactor of (c, r), transposed: the adjugate.
            const size_t r0 = (c + 1) % 3, r1 = (c + 2) % 3, c0 = (r + 1) % 3, c1 = (r + 2) % 3;
            inverse[c * 4 + r] = float((at(r0, c0) * at(r1, c1) - at(r0, c1) * at(r1, c0)) / det);
        }
    for (size_t r = 0; r < 3; ++r)
        inverse[12 + r] = -(inverse[r] * m[12] + inverse[4 + r] * m[13] + inverse[8 + r] * m[14]);
    return inverse;
}

} // namespace

ScenePoser::ScenePoser(const render_cli::SceneContent& content,
                       const render_cli::RenderOptions& options)
    : content_(content), palettes_(content.draws.size()),
      spinDegrees_(std::max<size_t>(options.objects.size(), 1), 0.0) {
    for (const render_cli::SceneDraw& draw : content.draws) {
        // The draw's own placement under its object's transform (a model's centring).
        const render_cli::Transform transform = draw.object < options.objects.size()
                                                    ? options.objects[draw.object].transform
                                                    : render_cli::Transform{};
        placements_.push_back(
            multiply(inverseAffine(render_cli::objectMatrix(transform)), draw.model));
        if (draw.pose && draw.pose->clip && draw.pose->skeleton)
            clipSeconds_ =
                std::max(clipSeconds_, draw.pose->skeleton->animations[*draw.pose->clip].duration);
    }
}

void ScenePoser::advance(AnimationControls& animation, double wallSeconds,
                         std::span<const render_cli::Transform> transforms,
                         std::vector<DrawItem>& items, render_cli::OrbitCamera& camera) {
    // The step since the last frame moves everything on, the time set for this frame (a scrub,
    // a script's "clip time") as it is: frame 0 of a run shows time 0.
    const double step = animation.playing && advanced_
                            ? animation.fixedStep.value_or(wallSeconds) * animation.speed
                            : 0.0;
    advanced_ = true;
    if (animation.seconds == shownSeconds_)
        animation.seconds += step;
    shownSeconds_ = animation.seconds;
    lightOrbitDegrees_ += step * animation.lightOrbitDegreesPerSecond;
    cameraOrbitDegrees_ += step * animation.cameraOrbitDegreesPerSecond;
    if (animation.zoomPerSecond != 0)
        camera.distance = std::clamp(float(camera.distance + step * animation.zoomPerSecond),
                                     render_cli::OrbitCamera::kMinDistance,
                                     render_cli::OrbitCamera::kMaxDistance);
    for (size_t object = 0; object < spinDegrees_.size(); ++object)
        if (object < animation.spinDegreesPerSecond.size())
            spinDegrees_[object] += step * animation.spinDegreesPerSecond[object];

    for (size_t i = 0; i < items.size() && i < content_.draws.size(); ++i) {
        const render_cli::SceneDraw& draw = content_.draws[i];
        if (draw.pose) {
            palettes_[i] = render_cli::posedJoints(*draw.pose, animation.seconds);
            items[i].joints = palettes_[i];
        }
        const render_cli::Transform transform =
            posedTransform(draw.object, draw.object < transforms.size() ? transforms[draw.object]
                                                                        : render_cli::Transform{});
        const Mat4 placed = multiply(render_cli::objectMatrix(transform), placements_[i]);
        std::copy(placed.begin(), placed.end(), items[i].model);
    }
}

render_cli::Transform ScenePoser::posedTransform(size_t object,
                                                 render_cli::Transform transform) const {
    if (object < spinDegrees_.size() && spinDegrees_[object] != 0)
        transform.spinDegrees += float(std::fmod(spinDegrees_[object], 360.0));
    return transform;
}

} // namespace hatch::viewer
