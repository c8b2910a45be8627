// writeOutputs: the frames as PNGs and the GIF, as one FileSet: all of them or none.
#include "gif_writer.hpp"
#include "output_plan.hpp"

#include "hatch/bake/file_set.hpp"

namespace hatch::render_cli {

std::variant<std::vector<std::string>, RenderFailure>
writeOutputs(const OutputPlan& plan, const std::vector<bake::Image8>& frames,
             uint32_t framesPerSecond) {
    bake::FileSet files;
    for (size_t i = 0; i < plan.pngs.size() && i < frames.size(); ++i) {
        auto png = bake::encodePng(frames[i], plan.pngs[i]);
        if (!png)
            return runtimeError(png.error().message);
        if (auto added = files.add(plan.pngs[i], std::move(*png)); !added)
            return runtimeError(added.error().message);
    }
    if (!plan.gif.empty()) {
        auto gif = encodeGif(plan.gif, frames, framesPerSecond);
        if (!gif)
            return runtimeError(gif.error().message);
        if (auto added = files.add(plan.gif, std::move(*gif)); !added)
            return runtimeError(added.error().message);
    }
    if (auto committed = files.commit(); !committed)
        return runtimeError(committed.error().message);
    return files.paths();
}

} // namespace hatch::render_cli
