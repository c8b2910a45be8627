// ScenePoser: the timeline applied to the scene's draw items each frame. Skinned parts play
// their clips at the timeline's time (hatch-render's posedJoints, so the strokes stay on the
// skinned surface: the renderer skins the same palette), spinning objects turn about the
// vertical axis through their origin, and the camera zooms.
#pragma once

#include "render_options.hpp"
#include "scene_objects.hpp"
#include "viewer_animation.hpp"

#include "hatch/renderer.hpp"

#include <array>
#include <span>
#include <vector>

namespace hatch::viewer {

class ScenePoser {
public:
    /// `content` must outlive the poser.
    ScenePoser(const render_cli::SceneContent& content, const render_cli::RenderOptions& options);

    /// Advances the timeline by `wallSeconds` (or animation.fixedStep) since the last frame when
    /// it plays (unless its time was just set: a scrub), then poses `items` (one per content
    /// draw) and zooms `camera`.
    void advance(AnimationControls& animation, double wallSeconds,
                 std::span<const render_cli::Transform> transforms, std::vector<DrawItem>& items,
                 render_cli::OrbitCamera& camera);

    /// `transform` of object `object` turned by the spin so far (Transform::spinDegrees): the
    /// transform its items are drawn with, and saved with.
    render_cli::Transform posedTransform(size_t object, render_cli::Transform transform) const;

    /// The longest clip a skinned part plays, in seconds; 0 without clips.
    double clipSeconds() const { return clipSeconds_; }

    /// Degrees the lights have turned about +Y (AnimationControls::lightOrbitDegreesPerSecond).
    double lightOrbitDegrees() const { return lightOrbitDegrees_; }
    /// Degrees the camera has orbited (AnimationControls::cameraOrbitDegreesPerSecond).
    double cameraOrbitDegrees() const { return cameraOrbitDegrees_; }

private:
    const render_cli::SceneContent& content_;
    std::vector<std::array<float, 16>> placements_; ///< per draw: its model after the object's
    std::vector<std::vector<float>> palettes_;      ///< per draw: this frame's joints
    std::vector<double> spinDegrees_;               ///< per object
    double clipSeconds_ = 0;
    double lightOrbitDegrees_ = 0;
    double cameraOrbitDegrees_ = 0;
    double shownSeconds_ = 0; ///< the timeline's time of the last frame posed
    bool advanced_ = false;   ///< a frame was posed: the next one steps
};

} // namespace hatch::viewer
