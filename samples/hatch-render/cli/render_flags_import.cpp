// The model import flags: up axis, rotation, strict textures, the import report.
#include "render_flags.hpp"
#include "value_parse.hpp"

namespace hatch::render_cli {

namespace {

Result<void> setUp(std::string_view value, RenderOptions& options) {
    auto up = assets::parseUpAxis(value);
    if (!up)
        return up.error();
    options.importing.up = *up;
    return {};
}

Result<void> setRotate(std::string_view value, RenderOptions& options) {
    auto degrees = parseNumbers(value, 3, kCoordinateRange);
    if (!degrees)
        return degrees.error();
    options.importing.rotate = std::array<float, 3>{(*degrees)[0], (*degrees)[1], (*degrees)[2]};
    return {};
}

} // namespace

std::vector<RenderFlag> importFlags() {
    return {
        {"up", "x|y|z|-x|-y|-z",
         "the up axis of every model, replacing what the file says (Collada <up_axis>, FBX "
         "UpAxis; other files are taken as +Y up); the model is turned so that it points up "
         "(+Y)",
         setUp},
        {"rotate", "X,Y,Z",
         "turn every object by these degrees about X, then Y, then Z (after --up), replacing "
         "the scene's rotate",
         setRotate},
        {"strict-textures", "",
         "a model texture that is missing or cannot be decoded is an error (exit 2); without "
         "it the model renders without that texture and a warning names it",
         [](std::string_view, RenderOptions& options) -> Result<void> {
             options.importing.strictTextures = true;
             return {};
         }},
        {"info", "",
         "print what the import made of each model (up axis, per mesh: triangles, UVs and "
         "their measured quality, sides, alpha, vertex colours, warnings) and exit without "
         "rendering",
         [](std::string_view, RenderOptions& options) -> Result<void> {
             options.importing.info = true;
             return {};
         }},
    };
}

} // namespace hatch::render_cli
