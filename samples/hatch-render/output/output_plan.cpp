// planOutputs: output paths from --out and --frames, and the up-front directory checks.
#include "output_plan.hpp"

#include "hatch/samples/output_check.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace hatch::render_cli {

namespace {

bool hasPngExtension(const fs::path& path) {
    std::string extension = path.extension().string();
    for (char& c : extension)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return extension == ".png" && !path.stem().empty();
}

std::string numbered(const fs::path& stem, uint32_t frame) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "_%04u.png", frame);
    return stem.string() + suffix;
}

} // namespace

std::variant<OutputPlan, RenderFailure> planOutputs(const RenderOptions& options) {
    const fs::path out(options.out);
    if (!hasPngExtension(out))
        return badInput("--out " + quoted(options.out) + ": expected a file name ending in .png");
    OutputPlan plan;
    plan.directory = out.has_parent_path() ? out.parent_path().string() : std::string(".");
    if (auto failure = samples::checkOutputFolder(plan.directory))
        return *failure;

    const fs::path stem = out.parent_path() / out.stem();
    const Animation& animation = options.animation;
    if (!animation.numbered)
        plan.pngs.push_back(options.out);
    else
        for (uint32_t i = 0; i < animation.frames; ++i)
            plan.pngs.push_back(numbered(stem, i));
    if (animation.frames > 1)
        plan.gif = stem.string() + ".gif";

    for (const std::string& path : plan.pngs)
        if (auto failure = samples::checkOutputFile(path))
            return *failure;
    if (!plan.gif.empty())
        if (auto failure = samples::checkOutputFile(plan.gif))
            return *failure;
    return plan;
}

} // namespace hatch::render_cli
