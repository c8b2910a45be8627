// What the timeline and the rigid animation edit: the skinned clips' time, play, pause and
// speed, each object's spin, and the scripted camera zoom and light orbit (as hatch-render's
// --zoom and --light-orbit, per second of the timeline instead of over the frames).
#pragma once

#include <optional>
#include <vector>

namespace hatch::viewer {

struct AnimationControls {
    bool playing = true;
    float speed = 1.0f;     ///< timeline seconds per second
    double seconds = 0;     ///< the timeline: skinned clips play at their start time + this
    double lastAdvance = 0; ///< wall-clock seconds of the last advance (internal)
    /// Per object: degrees a second about the vertical axis through the object's origin.
    std::vector<float> spinDegreesPerSecond;
    float lightOrbitDegreesPerSecond = 0;  ///< every light about +Y
    float cameraOrbitDegreesPerSecond = 0; ///< the camera's azimuth
    float zoomPerSecond = 0;               ///< camera distance change a second (units)
    /// Non-interactive runs step the timeline by this many seconds a frame (a steady clock
    /// for tests and recordings); unset: wall-clock time.
    std::optional<double> fixedStep;
};

} // namespace hatch::viewer
