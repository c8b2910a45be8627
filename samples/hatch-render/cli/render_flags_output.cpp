// The scene, TAM, image, device and output flags.
#include "render_flags.hpp"
#include "scene_json.hpp"
#include "value_parse.hpp"

namespace hatch::render_cli {

namespace {

constexpr uint32_t kMaxImageSize = 8192;

Result<void> setMesh(std::string_view value, RenderOptions& options) {
    auto mesh = parseChoice<MeshKind>(value, {{"sphere", MeshKind::Sphere},
                                              {"torus", MeshKind::Torus},
                                              {"plane", MeshKind::Plane},
                                              {"knot", MeshKind::Knot}});
    if (!mesh)
        return mesh.error();
    SceneObject object;
    object.mesh = *mesh;
    object.origin = "--mesh";
    options.objects = {object};
    options.sources.objectsFromScene = false;
    return {};
}

Result<void> setModel(std::string_view value, RenderOptions& options) {
    if (value.empty())
        return makeError("expected a model file");
    SceneObject object;
    object.mesh = MeshKind::Model;
    object.modelPath = std::string(value);
    object.origin = "--model";
    options.objects = {object};
    options.sources.objectsFromScene = false;
    return {};
}

Result<void> setTam(std::string_view value, RenderOptions& options) {
    if (value.empty())
        return makeError("expected a .ktx2 file");
    options.tamPath = std::string(value);
    options.sources.tamFromScene = false;
    if (options.sources.specFromScene) { // the scene's TAM spec gives way to the file
        options.spec = defaultRenderSpec();
        options.sources.specFromScene = false;
    }
    return {};
}

Result<void> setScene(std::string_view value, RenderOptions& options) {
    if (value.empty())
        return makeError("expected a .json file");
    return applySceneFile(std::string(value), options);
}

ApplyFlag imageSize(uint32_t RenderOptions::*field) {
    return [field](std::string_view value, RenderOptions& options) -> Result<void> {
        auto size = parseCount(value, 1, kMaxImageSize);
        if (!size)
            return size.error();
        options.*field = *size;
        return {};
    };
}

ApplyFlag nonEmptyText(std::string RenderOptions::*field, std::string what) {
    return [field, what](std::string_view value, RenderOptions& options) -> Result<void> {
        if (value.empty())
            return makeError("expected " + what);
        options.*field = std::string(value);
        return {};
    };
}

Result<void> noValue(std::string_view, RenderOptions&) {
    return {};
}

} // namespace

std::vector<RenderFlag> outputFlags() {
    const std::string maxSize = std::to_string(kMaxImageSize);
    return {
        {"scene", "FILE.json",
         "read the objects, camera, lights, shading, TAM, image size, animation and output "
         "from a scene file (docs/scenes.md); flags after --scene override its values",
         setScene},
        {"mesh", "sphere|torus|plane|knot", "the mesh to draw (default: knot)", setMesh},
        {"model", "FILE",
         "draw a model file (glTF 2.0 .gltf/.glb, OBJ, Collada .dae, DirectX .x, ...) instead "
         "of a mesh, centred and scaled to fit in -1..1 like the meshes",
         setModel},
        {"tam", "FILE.ktx2",
         "a TAM baked by hatch-bake; without it a TAM is baked on the fly on the GPU from the "
         "TAM spec flags below",
         setTam},
        {"width", "N", "image width in pixels (1.." + maxSize + ", default: 640)",
         imageSize(&RenderOptions::width)},
        {"height", "N", "image height in pixels (1.." + maxSize + ", default: 480)",
         imageSize(&RenderOptions::height)},
        {"out", "FILE.png",
         "the image to write (default: out/render.png); missing directories are created; "
         "with --frames: FILE_0000.png, FILE_0001.png, ... and, for more than one frame, the "
         "animated FILE.gif",
         nonEmptyText(&RenderOptions::out, "a .png file")},
        {"base-dir", "DIR",
         "sandbox for scene files from elsewhere: every file read or written (TAM, stroke "
         "image, models and the files they name, textures, output) must lie under DIR, after "
         "'..' and symlinks are resolved; models only in the formats the import pre-scan "
         "checks (docs/security.md)",
         nonEmptyText(&RenderOptions::baseDir, "a folder")},
        {"device", "auto|lavapipe|gpu|NAME",
         "Vulkan device; NAME is a substring of the device name; HATCH_DEVICE overrides auto "
         "(default: auto)",
         nonEmptyText(&RenderOptions::device, "auto, lavapipe, gpu or a device name")},
        {"validation", "",
         "enable the Vulkan validation layers; any validation warning or error fails the run "
         "(exit 1, nothing written)",
         [](std::string_view, RenderOptions& options) -> Result<void> {
             options.validation = true;
             return {};
         }},
        {"help", "", "print this help and exit", noValue},
        {"version", "", "print the version and exit", noValue},
    };
}

} // namespace hatch::render_cli
