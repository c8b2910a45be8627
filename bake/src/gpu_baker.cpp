// The GPU baker: records batches of bake steps (pyramid → score → select → draw) into one
// command buffer, submits, and reads back only the cell state between batches.
#include "hatch/bake/gpu_baker.hpp"

#include "bake_plan.hpp"
#include "gpu_resources.hpp"

#include <chrono>
#include <cstring>

namespace hatch::bake {

using namespace detail;

struct GpuBaker::Impl {
    GpuContext ctx;
    GpuPipelines pipelines;
};

GpuBaker::GpuBaker(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GpuBaker::GpuBaker(GpuBaker&&) noexcept = default;
GpuBaker& GpuBaker::operator=(GpuBaker&&) noexcept = default;
GpuBaker::~GpuBaker() = default;

Result<GpuBaker> GpuBaker::create(const DeviceHandles& device) {
    auto ctx = GpuContext::create(device);
    if (!ctx)
        return ctx.error();
    auto pipelines = GpuPipelines::create(*ctx);
    if (!pipelines)
        return pipelines.error();
    auto impl = std::make_unique<Impl>();
    impl->ctx = std::move(*ctx);
    impl->pipelines = std::move(*pipelines);
    return GpuBaker(std::move(impl));
}

namespace {

/// Records one bake step for the cell whose parameters are bound.
void recordStep(const GpuContext& ctx, const GpuPipelines& pl, const GpuBakeBuffers& buf,
                VkCommandBuffer cmd, const TamSpec& spec, uint32_t level) {
    const vk::Dispatch& fn = *ctx.device.fn;
    const uint32_t finest = spec.finestSize;
    const uint32_t receiving = spec.levelCount - level;
    const uint32_t depth = pyramidDepth(log2u(finest));
    auto bind = [&](const vk::ComputePipeline& p) {
        fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.get());
    };
    auto push = [&](uint32_t stage) {
        fn.vkCmdPushConstants(cmd, pl.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                              sizeof(uint32_t), &stage);
    };
    auto groups = [](uint32_t n, uint32_t g) { return (n + g - 1) / g; };

    bind(pl.whiteness);
    push(0);
    fn.vkCmdDispatch(cmd, groups(finest, 8), groups(finest, 8), receiving);
    vk::computeBarrier(fn, cmd);
    bind(pl.reduce);
    for (uint32_t k = 0; k < depth; ++k) {
        push(k);
        const uint32_t n = finest >> (k + 1);
        fn.vkCmdDispatch(cmd, groups(n, 8), groups(n, 8), receiving);
        vk::computeBarrier(fn, cmd);
    }
    bind(pl.expand);
    for (uint32_t kk = depth; kk > 0; --kk) {
        push(kk - 1);
        const uint32_t n = finest >> (kk - 1);
        fn.vkCmdDispatch(cmd, groups(n, 8), groups(n, 8), receiving);
        vk::computeBarrier(fn, cmd);
    }
    bind(pl.score);
    fn.vkCmdDispatch(cmd, groups(buf.candidateCapacity, 64), 1, 1);
    vk::computeBarrier(fn, cmd);
    bind(pl.select);
    fn.vkCmdDispatch(cmd, 1, 1, 1);
    vk::computeBarrier(fn, cmd);
    bind(pl.draw);
    fn.vkCmdDispatch(cmd, groups(finest, 64), receiving, 1);
    vk::computeBarrier(fn, cmd);
}

} // namespace

Result<Tam> GpuBaker::bake(const TamSpec& spec, const StrokeProfile& profile,
                           const ProgressCallback& progress) {
    if (std::string problem = validate(spec); !problem.empty())
        return makeError(problem);
    if (profile.width == 0 || profile.height == 0 ||
        profile.darkness.size() != size_t(profile.width) * profile.height)
        return makeError("stroke profile is empty or malformed");
    const auto start = std::chrono::steady_clock::now();
    const GpuContext& ctx = impl_->ctx;
    const GpuPipelines& pl = impl_->pipelines;
    const vk::Dispatch& fn = *ctx.device.fn;

    auto buffers = GpuBakeBuffers::create(ctx, pl, spec, makeTables(profile));
    if (!buffers)
        return buffers.error();
    GpuBakeBuffers& buf = *buffers;
    auto oneShot = vk::OneShot::create(ctx.device, ctx.queue, ctx.queueFamily);
    if (!oneShot)
        return oneShot.error();

    Tam tam = makeEmptyTam(spec);
    tam.device = ctx.deviceName;
    const uint32_t cells = spec.toneCount * spec.levelCount;
    uint32_t strokesSeen = 0;

    // The state starts all white.
    std::memset(buf.params.mapped(), 0, sizeof(CellParams));
    {
        auto cmd = oneShot->begin();
        if (!cmd)
            return cmd.error();
        buf.recordClear(ctx, *cmd);
        if (auto r = oneShot->submitAndWait(); !r)
            return r.error();
    }

    for (uint32_t tone = 0; tone < spec.toneCount; ++tone) {
        std::vector<uint32_t> added(spec.levelCount), steps(spec.levelCount);
        for (uint32_t level = 0; level < spec.levelCount; ++level) {
            const CellParams params = makeCellParams(spec, tone, level);
            std::memcpy(buf.params.mapped(), &params, sizeof params);
            buf.params.flush();
            bool first = true;
            CellState state{};
            while (true) {
                auto cmd = oneShot->begin();
                if (!cmd)
                    return cmd.error();
                fn.vkCmdBindDescriptorSets(*cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
                                           pl.layout.get(), 0, 1, &buf.set, 0, nullptr);
                uint32_t batch = 0;
                if (first) {
                    fn.vkCmdBindPipeline(*cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
                                         pl.beginCell.get());
                    fn.vkCmdDispatch(*cmd, 1, 1, 1);
                    vk::computeBarrier(fn, *cmd);
                    // Read the state once before guessing how many steps the cell needs.
                    batch = 0;
                } else {
                    batch = estimateSteps(spec, params, state);
                }
                for (uint32_t s = 0; s < batch; ++s)
                    recordStep(ctx, pl, buf, *cmd, spec, level);
                buf.recordStateReadback(ctx, *cmd);
                if (auto r = oneShot->submitAndWait(); !r)
                    return r.error();
                state = buf.readState();
                first = false;
                if (state.done != 0u)
                    break;
                if (state.strokeCount >= buf.strokeCapacity)
                    return makeError("bake exceeded its stroke capacity of " +
                                     std::to_string(buf.strokeCapacity));
            }
            added[level] = state.added;
            steps[level] = state.step;
            // Record the cell's strokes (read back with the state).
            if (state.strokeCount > strokesSeen) {
                auto cmd = oneShot->begin();
                if (!cmd)
                    return cmd.error();
                buf.recordStrokeReadback(ctx, *cmd, strokesSeen, state.strokeCount);
                if (auto r = oneShot->submitAndWait(); !r)
                    return r.error();
                for (const auto& s : buf.readStrokes(strokesSeen, state.strokeCount))
                    tam.strokes.push_back({s[0], s[1], s[2], s[3], tone, level});
                strokesSeen = state.strokeCount;
            }
            if (progress) {
                const uint32_t doneCells = tone * spec.levelCount + level + 1;
                progress({doneCells, cells, state.strokeCount, double(doneCells) / cells});
            }
        }
        // Snapshot the column.
        auto cmd = oneShot->begin();
        if (!cmd)
            return cmd.error();
        buf.recordImageReadback(ctx, *cmd);
        if (auto r = oneShot->submitAndWait(); !r)
            return r.error();
        const auto dark = buf.readImages();
        for (uint32_t l = 0; l < spec.levelCount; ++l) {
            auto img = tam.image(tone, tam.mipOfLevel(l));
            const uint32_t* src = dark.data() + buf.imageOffset[l];
            for (size_t i = 0; i < img.size(); ++i)
                img[i] = intensityOf(src[i]);
        }
        reportTone(tam, tone, added, steps);
    }
    boxFilterSmallMips(tam);
    tam.bakeSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return tam;
}

} // namespace hatch::bake
