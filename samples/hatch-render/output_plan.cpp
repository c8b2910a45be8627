// planOutputs: output paths from --out and --frames, and the up-front directory checks.
#include "output_plan.hpp"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include <unistd.h>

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

/// The directory exists and is writable, or can be created: its nearest existing ancestor is
/// a writable directory.
std::optional<RenderFailure> checkDirectory(const fs::path& directory) {
    fs::path existing = directory;
    std::error_code ec;
    while (!fs::exists(fs::symlink_status(existing, ec))) {
        if (!existing.has_parent_path() || existing.parent_path() == existing) {
            existing = existing.is_absolute() ? existing.root_path() : fs::path(".");
            break;
        }
        existing = existing.parent_path();
    }
    const fs::file_status status = fs::status(existing, ec);
    if (!fs::exists(status))
        return badInput("cannot create output directory " + quoted(directory.string()));
    if (!fs::is_directory(status))
        return badInput(existing == directory
                            ? "output directory " + quoted(directory.string()) +
                                  " is not a directory"
                            : "cannot create output directory " + quoted(directory.string()) +
                                  ": " + quoted(existing.string()) + " is not a directory");
    if (::access(existing.c_str(), W_OK | X_OK) != 0)
        return badInput("cannot write to output directory " + quoted(existing.string()) + ": " +
                        std::generic_category().message(errno));
    return std::nullopt;
}

std::optional<RenderFailure> checkFileSlot(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec))
        return badInput("output path " + quoted(path) + " is a directory");
    return std::nullopt;
}

} // namespace

std::variant<OutputPlan, RenderFailure> planOutputs(const RenderOptions& options) {
    const fs::path out(options.out);
    if (!hasPngExtension(out))
        return badInput("--out " + quoted(options.out) + ": expected a file name ending in .png");
    OutputPlan plan;
    plan.directory = out.has_parent_path() ? out.parent_path().string() : std::string(".");
    if (auto failure = checkDirectory(plan.directory))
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
        if (auto failure = checkFileSlot(path))
            return *failure;
    if (!plan.gif.empty())
        if (auto failure = checkFileSlot(plan.gif))
            return *failure;
    return plan;
}

} // namespace hatch::render_cli
