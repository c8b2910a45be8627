// The scene, TAM, image, device and output flags.
#include "render_flags.hpp"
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
    options.mesh = *mesh;
    return {};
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
        {"mesh", "sphere|torus|plane|knot", "the mesh to draw (default: knot)", setMesh},
        {"tam", "FILE.ktx2",
         "a TAM baked by hatch-bake; without it a TAM is baked on the fly on the GPU from the "
         "TAM spec flags below",
         nonEmptyText(&RenderOptions::tamPath, "a .ktx2 file")},
        {"width", "N", "image width in pixels (1.." + maxSize + ", default: 640)",
         imageSize(&RenderOptions::width)},
        {"height", "N", "image height in pixels (1.." + maxSize + ", default: 480)",
         imageSize(&RenderOptions::height)},
        {"out", "FILE.png",
         "the image to write (default: out/render.png); missing directories are created; "
         "with --frames: FILE_0000.png, FILE_0001.png, ... and, for more than one frame, the "
         "animated FILE.gif",
         nonEmptyText(&RenderOptions::out, "a .png file")},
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
