// The parsed command line of hatch-render: the scene, the TAM, the camera, the lights, the
// shading, the animation and the output.
#pragma once

#include "render_failure.hpp"

#include "hatch/bake/tam_spec.hpp"
#include "hatch/renderer.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hatch::render_cli {

enum class MeshKind { Sphere, Torus, Plane, Knot };

/// The camera orbits the origin, looking at it with +Y up.
struct OrbitCamera {
    float distance = 3.0f;
    float azimuthDegrees = 0.0f;    ///< 0 = on +Z, growing towards +X
    float elevationDegrees = 20.0f; ///< above the XZ plane
};

struct Animation {
    uint32_t frames = 1;
    bool numbered = false;          ///< --frames given: FILE_0000.png … instead of FILE.png
    float orbitDegrees = 0.0f;      ///< camera azimuth sweep over all frames
    float lightOrbitDegrees = 0.0f; ///< rotation of every light about +Y over all frames
    std::optional<std::array<float, 2>> zoom; ///< camera distance, first frame to last
    uint32_t framesPerSecond = 10;            ///< of the GIF
};

/// The spec of a TAM baked on the fly: small enough to start quickly.
bake::TamSpec defaultRenderSpec();

/// The light used when no --light is given: directional, from the upper left front.
Light defaultLight();

/// Shading::tiling without --tiling: strokes of about their baked size on each mesh's UVs.
float defaultTiling(MeshKind mesh);

struct RenderOptions {
    MeshKind mesh = MeshKind::Knot;
    std::string tamPath;                      ///< empty: bake `spec` on the fly
    bake::TamSpec spec = defaultRenderSpec(); ///< only without --tam
    bool specFlagsGiven = false;
    uint32_t width = 640;
    uint32_t height = 480;
    OrbitCamera camera;
    std::vector<Light> lights; ///< at most kMaxLights; empty: defaultLight()
    Shading shading;
    bool tilingGiven = false; ///< else shading.tiling = defaultTiling(mesh)
    std::array<float, 4> objectColor = {1, 1, 1, 1};
    Animation animation;
    std::string device = "auto"; ///< ContextOptions::device
    bool validation = false;     ///< any validation message fails the run
    std::string out = "out/render.png";
};

enum class RenderCommand { Render, Help, Version };

struct ParsedCommandLine {
    RenderCommand command = RenderCommand::Render;
    RenderOptions options; ///< meaningful for RenderCommand::Render
};

/// Parses the arguments after the program name. Every value is range-checked here, so a
/// successful parse needs only the --tam file and the output path checked before rendering.
std::variant<ParsedCommandLine, RenderFailure>
parseCommandLine(std::span<const std::string_view> args);

/// The --help text.
std::string usageText();

} // namespace hatch::render_cli
