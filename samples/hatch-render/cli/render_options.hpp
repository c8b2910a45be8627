// The parsed command line of hatch-render: the scene, the TAM, the camera, the lights, the
// shading, the animation and the output.
#pragma once

#include "render_failure.hpp"

#include "hatch/assets/up_axis.hpp"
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

enum class MeshKind { Sphere, Torus, Plane, Knot, Model };

/// Applied to an object as translate * rotate * scale; the rotation turns about X first,
/// then Y, then Z.
struct Transform {
    std::array<float, 3> translate = {0, 0, 0};
    std::array<float, 3> rotateDegrees = {0, 0, 0};
    std::array<float, 3> scale = {1, 1, 1};
    /// Degrees about the vertical axis through `translate`, after the rotation (hatch-viewer's
    /// spin: "spin" in a scene file's transform).
    float spinDegrees = 0;
};

/// Where an object's surface texture (Shading::surface shows it) comes from.
enum class ObjectTexture {
    Auto, ///< the model's own base-colour textures; none for a procedural mesh
    Off,  ///< none
    File, ///< SceneObject::texturePath, on the mesh's UVs
};

/// An animation clip of a model file, by index (in the file's order) or by name.
struct ClipChoice {
    std::variant<uint32_t, std::string> clip;
    std::string origin; ///< for messages: "objects[0].animation", "--animation 'walk'"
};

/// One thing in the scene: a procedural mesh or a model file.
struct SceneObject {
    MeshKind mesh = MeshKind::Knot;
    std::string modelPath;     ///< MeshKind::Model
    bool normalize = true;     ///< Model: centred and scaled to fit the unit sphere's box
    uint32_t segments = 0;     ///< 0: the mesh's default tessellation
    uint32_t tubeSegments = 0; ///< knot and torus, around the tube; 0: default
    Transform transform;
    std::array<float, 4> color = {1, 1, 1, 1}; ///< multiplies a model's own base colours
    ObjectTexture texture = ObjectTexture::Auto;
    std::string texturePath;     ///< ObjectTexture::File
    std::optional<float> tiling; ///< else Material::tiling from --tiling, else defaultTiling
    /// Model: the clip its skinned parts play (frame i at animationTime + i / fps seconds);
    /// none: the rest pose.
    std::optional<ClipChoice> animation;
    float animationTime = 0; ///< seconds into the clip at frame 0, >= 0
    std::string origin;      ///< for messages: "objects[2]", "--model", ...
    /// The object's own material: shading flags (name without "--", value as on the command
    /// line; switches "true" or "false") applied over the scene's shading, in order.
    std::vector<std::pair<std::string, std::string>> shading;
    std::string tam; ///< the name of one of RenderOptions::tams; empty: the scene's TAM
    /// Model: its up axis, replacing the file's (RenderOptions::up replaces this).
    std::optional<assets::UpAxis> up;
    /// Model: a texture it cannot read fails the render instead of a warning.
    bool strictTextures = false;
    /// hatch-viewer's spin of the object, degrees a second of its timeline ("spin-speed"; a
    /// still of hatch-render shows the scene at the saved spin, Transform::spinDegrees).
    float spinDegreesPerSecond = 0;
};

/// How model files are imported (the "Model import" flags): they apply to every model object.
struct ImportFlags {
    std::optional<assets::UpAxis> up;           ///< --up: replaces the files' and objects'
    std::optional<std::array<float, 3>> rotate; ///< --rotate: replaces every object's rotate
    bool strictTextures = false;                ///< --strict-textures
    bool info = false; ///< --info: print each mesh's import report and stop, rendering nothing
};

/// A TAM besides the scene's own (RenderOptions::tamPath / spec), by name: a file, or a spec to
/// bake.
struct NamedTam {
    std::string name;
    std::string path; ///< empty: bake `spec`
    bake::TamSpec spec;
    std::string origin; ///< for messages: "tams.ink45"
};

/// The camera orbits the origin, looking at it with +Y up.
struct OrbitCamera {
    /// The distances `--camera-distance` and a scene file's camera.distance accept; hatch-viewer
    /// zooms within them, so that a scene it saves always loads.
    static constexpr float kMinDistance = 0.1f, kMaxDistance = 45.0f;
    float distance = 3.0f;
    float azimuthDegrees = 0.0f;    ///< 0 = on +Z, growing towards +X
    float elevationDegrees = 20.0f; ///< above the XZ plane
    float fovDegrees = 45.83662f;   ///< vertical field of view (0.8 radians)
    /// The camera moved sideways and up by this much (world units along its own right and up
    /// axes) after it is placed: it looks past the origin (hatch-viewer's middle-button pan).
    std::array<float, 2> pan = {0, 0};
};

struct Animation {
    uint32_t frames = 1;
    bool numbered = false;          ///< --frames given: FILE_0000.png … instead of FILE.png
    float orbitDegrees = 0.0f;      ///< camera azimuth sweep over all frames
    float lightOrbitDegrees = 0.0f; ///< rotation of every light about +Y over all frames
    std::optional<std::array<float, 2>> zoom; ///< camera distance, first frame to last
    uint32_t framesPerSecond = 10;            ///< of the GIF; model clips advance 1 / fps s a frame
    /// hatch-viewer's rates, per second of its timeline (a scene file's "orbit-speed",
    /// "light-orbit-speed", "zoom-speed"; hatch-render reads them and does not animate with
    /// them: its frames follow the sweeps above).
    float orbitDegreesPerSecond = 0;      ///< the camera's azimuth
    float lightOrbitDegreesPerSecond = 0; ///< every light about +Y
    float zoomPerSecond = 0;              ///< the camera distance, units a second
    /// hatch-viewer's timeline: its speed (timeline seconds a second, "clip-speed") and whether
    /// it plays ("clip-playing"); hatch-render reads them and poses its clips at
    /// SceneObject::animationTime (the viewer saves the time it shows there).
    float clipSpeed = 1.0f;
    bool clipPlaying = true;
};

/// The shading of hatch-render: one material for every object, and the frame's ambient light.
struct ShadingOptions {
    Material material;
    float ambientColor[3] = {1, 1, 1};
    float ambientStrength = 0.0f;
};

/// The spec of a TAM baked on the fly: the default spec (bakes are cached: tam_cache.hpp).
bake::TamSpec defaultRenderSpec();

/// The light used when no --light is given: directional, from the upper left front.
Light defaultLight();

/// The tiling of an object without its own and without --tiling: strokes of about their
/// baked size on each mesh's UVs.
float defaultTiling(MeshKind mesh);

/// Where the values of a RenderOptions field came from, so that flags after --scene can
/// replace what the scene file set.
struct ValueSources {
    bool objectsFromScene = false; ///< --mesh / --model after the scene replace its objects
    bool lightsFromScene = false;  ///< the first --light after the scene replaces its lights
    bool tamFromScene = false;     ///< spec flags after the scene replace its TAM file
    bool specFromScene = false;    ///< --tam after the scene replaces its TAM spec
};

struct RenderOptions {
    std::vector<SceneObject> objects;         ///< empty: one knot
    std::string tamPath;                      ///< empty: bake `spec` on the fly
    std::vector<NamedTam> tams;               ///< more TAMs, for objects that name them
    bake::TamSpec spec = defaultRenderSpec(); ///< only without --tam
    bool specFlagsGiven = false;              ///< on the command line
    uint32_t width = 640;
    uint32_t height = 480;
    uint32_t samples = 1;  ///< --msaa: 1, 2, 4 or 8 samples a pixel
    bool reverseZ = false; ///< --reverse-z: depth 1 near … 0 far, depth test GREATER
    OrbitCamera camera;
    std::vector<Light> lights; ///< at most kMaxLights; empty: defaultLight()
    ShadingOptions shading;
    bool tilingGiven = false; ///< --tiling: shading.tiling for every object
    /// --object-color: the colour of every object, replacing the scene's.
    std::optional<std::array<float, 4>> objectColor;
    /// --animation, --animation-time: the clip and start time of every model object,
    /// replacing the scene's.
    std::optional<ClipChoice> modelClip;
    std::optional<float> modelClipTime;
    ImportFlags importing;
    Animation animation;
    std::string device = "auto"; ///< ContextOptions::device
    bool validation = false;     ///< any validation message fails the run
    std::string out = "out/render.png";
    std::string scenePath; ///< the --scene file, for messages
    /// --base-dir: not empty, every file read or written (the TAM, the stroke image, models
    /// and the files they name, textures, the output) must lie under this folder.
    std::string baseDir;
    ValueSources sources;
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
