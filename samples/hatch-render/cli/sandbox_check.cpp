// checkSandbox.
#include "sandbox_check.hpp"

#include "hatch/assets/confine.hpp"

#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace hatch::render_cli {

namespace {

std::optional<RenderFailure> checkUnder(const std::string& base, const std::string& what,
                                        const std::string& path) {
    if (path.empty() || assets::pathIsUnder(base, path))
        return std::nullopt;
    return badInput(what + " " + quoted(path) + " is outside the base folder " + quoted(base));
}

} // namespace

std::optional<RenderFailure> checkSandbox(const RenderOptions& options) {
    const std::string& base = options.baseDir;
    if (base.empty())
        return std::nullopt;
    std::error_code ec;
    if (!fs::is_directory(base, ec))
        return badInput("--base-dir " + quoted(base) + " is not a directory");
    if (auto failure = checkUnder(base, "the TAM file", options.tamPath))
        return failure;
    if (options.tamPath.empty())
        if (auto failure = checkUnder(base, "the stroke image", options.spec.strokeImage))
            return failure;
    for (const SceneObject& object : options.objects) {
        if (auto failure = checkUnder(base, object.origin + ": the model", object.modelPath))
            return failure;
        if (auto failure = checkUnder(base, object.origin + ": the texture", object.texturePath))
            return failure;
    }
    return checkUnder(base, "the output", options.out);
}

} // namespace hatch::render_cli
