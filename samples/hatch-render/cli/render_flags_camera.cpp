// The camera and animation flags.
#include "render_flags.hpp"
#include "value_parse.hpp"

#include <limits>

namespace hatch::render_cli {

namespace {

constexpr uint32_t kMaxFrames = 1000;
constexpr uint32_t kMaxFramesPerSecond = 50;
/// Beyond the far plane (50, see frameView) a mesh of radius about 1 disappears.
const NumberRange kDistance{OrbitCamera::kMinDistance, OrbitCamera::kMaxDistance, true};
const NumberRange kElevation{-89.0f, 89.0f};
const NumberRange kFieldOfView{10.0f, 120.0f};

ApplyFlag cameraNumber(float OrbitCamera::*field, NumberRange range) {
    return [field, range](std::string_view value, RenderOptions& options) -> Result<void> {
        auto number = parseNumber(value, range);
        if (!number)
            return number.error();
        options.camera.*field = *number;
        return {};
    };
}

ApplyFlag animationAngle(float Animation::*field) {
    return [field](std::string_view value, RenderOptions& options) -> Result<void> {
        auto degrees = parseNumber(value);
        if (!degrees)
            return degrees.error();
        options.animation.*field = *degrees;
        return {};
    };
}

Result<void> setFrames(std::string_view value, RenderOptions& options) {
    auto frames = parseCount(value, 1, kMaxFrames);
    if (!frames)
        return frames.error();
    options.animation.frames = *frames;
    options.animation.numbered = true;
    return {};
}

Result<void> setMsaa(std::string_view value, RenderOptions& options) {
    auto samples = parseCount(value, 1, 8);
    if (!samples || (*samples & (*samples - 1)) != 0)
        return makeError("expected 1, 2, 4 or 8 samples a pixel");
    options.samples = *samples;
    return {};
}

Result<void> setReverseZ(std::string_view, RenderOptions& options) {
    options.reverseZ = true;
    return {};
}

Result<void> setCameraPan(std::string_view value, RenderOptions& options) {
    auto pan = parseNumbers(value, 2, kCoordinateRange);
    if (!pan)
        return pan.error();
    options.camera.pan = {(*pan)[0], (*pan)[1]};
    return {};
}

Result<void> setZoom(std::string_view value, RenderOptions& options) {
    auto distances = parseNumbers(value, 2, kDistance);
    if (!distances)
        return distances.error();
    options.animation.zoom = std::array<float, 2>{(*distances)[0], (*distances)[1]};
    return {};
}

/// An index when the value is all digits, else a name.
Result<void> setModelClip(std::string_view value, RenderOptions& options) {
    if (value.empty())
        return makeError("expected a clip index or name");
    const std::string origin = "--animation " + quoted(value);
    if (value.find_first_not_of("0123456789") == std::string_view::npos) {
        auto index = parseCount(value, 0, std::numeric_limits<uint32_t>::max());
        if (!index)
            return index.error();
        options.modelClip = ClipChoice{*index, origin};
    } else {
        options.modelClip = ClipChoice{std::string(value), origin};
    }
    return {};
}

Result<void> setModelClipTime(std::string_view value, RenderOptions& options) {
    auto seconds = parseNumber(value, NumberRange{0.0f, kUnbounded});
    if (!seconds)
        return seconds.error();
    options.modelClipTime = *seconds;
    return {};
}

Result<void> setFramesPerSecond(std::string_view value, RenderOptions& options) {
    auto fps = parseCount(value, 1, kMaxFramesPerSecond);
    if (!fps)
        return fps.error();
    options.animation.framesPerSecond = *fps;
    return {};
}

} // namespace

std::vector<RenderFlag> cameraFlags() {
    return {
        {"camera-distance", "D",
         "distance from the camera to the origin, which it looks at (0.1..45, default: 3)",
         cameraNumber(&OrbitCamera::distance, kDistance)},
        {"camera-azimuth", "DEG",
         "camera direction about +Y in degrees; 0 = on +Z, 90 = on +X (default: 0)",
         cameraNumber(&OrbitCamera::azimuthDegrees, {})},
        {"camera-elevation", "DEG",
         "camera height above the XZ plane in degrees (-89..89, default: 20)",
         cameraNumber(&OrbitCamera::elevationDegrees, kElevation)},
        {"camera-fov", "DEG", "vertical field of view in degrees (10..120, default: 45.8)",
         cameraNumber(&OrbitCamera::fovDegrees, kFieldOfView)},
        {"camera-pan", "X,Y",
         "move the camera sideways and up by X and Y world units after it is placed, so it "
         "looks past the origin (default: 0,0)",
         setCameraPan},
        {"msaa", "N",
         "samples a pixel, 1, 2, 4 or 8 as the device allows (multisample antialiasing; "
         "Vulkan devices allow 1 and 4; default: 1)",
         setMsaa},
        {"reverse-z", "", "reversed depth (1 near, 0 far; depth test GREATER), as engines use",
         setReverseZ},
        {"frames", "N",
         "render N frames (1.." + std::to_string(kMaxFrames) +
             ") as FILE_0000.png ...; more than one also makes FILE.gif",
         setFrames},
        {"orbit", "DEG",
         "turn the camera azimuth by DEG over the frames: frame i at DEG*i/N, so 360 loops "
         "seamlessly (default: 0)",
         animationAngle(&Animation::orbitDegrees)},
        {"zoom", "A,B",
         "camera distance from A at the first frame to B at the last, linearly (replaces "
         "--camera-distance)",
         setZoom},
        {"light-orbit", "DEG",
         "rotate every light about +Y by DEG over the frames: frame i by DEG*i/N (default: 0)",
         animationAngle(&Animation::lightOrbitDegrees)},
        {"fps", "N",
         "frame rate of the GIF, and of model animations (1.." +
             std::to_string(kMaxFramesPerSecond) + ", default: 10)",
         setFramesPerSecond},
        {"animation", "CLIP",
         "play animation clip CLIP (an index from 0, or a name) of every model, advancing 1/fps "
         "seconds a frame (replaces the scene's; default: none, the rest pose)",
         setModelClip},
        {"animation-time", "S",
         "seconds into the clip at the first frame (>= 0, replaces the scene's; default: 0)",
         setModelClipTime},
    };
}

} // namespace hatch::render_cli
