// writeOutputs: the frames as PNGs and the GIF; all of them or none.
#include "gif_writer.hpp"
#include "output_plan.hpp"

#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace hatch::render_cli {

namespace {

/// What has been created so far, to undo on failure.
class WrittenSoFar {
public:
    std::vector<std::string> files;
    std::vector<fs::path> directories; ///< outermost first

    ~WrittenSoFar() {
        if (committed_)
            return;
        std::error_code ignored;
        for (const std::string& file : files)
            fs::remove(file, ignored);
        for (auto it = directories.rbegin(); it != directories.rend(); ++it)
            fs::remove(*it, ignored); // only removes it if empty
    }
    void commit() { committed_ = true; }

private:
    bool committed_ = false;
};

std::optional<RenderFailure> createDirectory(const fs::path& directory, WrittenSoFar& written) {
    std::vector<fs::path> missing;
    std::error_code ec;
    for (fs::path p = directory; !p.empty() && !fs::exists(fs::symlink_status(p, ec));
         p = p.parent_path()) {
        missing.insert(missing.begin(), p);
        if (!p.has_parent_path() || p.parent_path() == p)
            break;
    }
    for (const fs::path& p : missing) {
        if (!fs::create_directory(p, ec) || ec)
            return runtimeError("cannot create output directory '" + p.string() +
                                "': " + ec.message());
        written.directories.push_back(p);
    }
    return std::nullopt;
}

} // namespace

std::variant<std::vector<std::string>, RenderFailure>
writeOutputs(const OutputPlan& plan, const std::vector<bake::Image8>& frames,
             uint32_t framesPerSecond) {
    WrittenSoFar written;
    if (auto failure = createDirectory(plan.directory, written))
        return *failure;
    for (size_t i = 0; i < plan.pngs.size() && i < frames.size(); ++i) {
        if (auto result = bake::writePng(frames[i], plan.pngs[i]); !result)
            return runtimeError(result.error().message);
        written.files.push_back(plan.pngs[i]);
    }
    if (!plan.gif.empty()) {
        if (auto result = writeGif(plan.gif, frames, framesPerSecond); !result)
            return runtimeError(result.error().message);
        written.files.push_back(plan.gif);
    }
    written.commit();
    return written.files;
}

} // namespace hatch::render_cli
