// The GPU baker: records batches of bake steps (pyramid → score → select → draw) into one
// command buffer, submits, and reads back only the cell state between batches.
#include "hatch/bake/gpu_baker.hpp"

#include "bake_plan.hpp"
#include "gpu_resources.hpp"
#include "gpu_step.hpp"
#include "gpu_timer.hpp"

#include <chrono>
#include <cstring>

namespace hatch::bake {

using namespace detail;

struct GpuBaker::Impl {
    GpuContext ctx;
    GpuPipelines pipelines;
    BakeTimings timings;
};

GpuBaker::GpuBaker(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GpuBaker::GpuBaker(GpuBaker&&) noexcept = default;
GpuBaker& GpuBaker::operator=(GpuBaker&&) noexcept = default;
GpuBaker::~GpuBaker() = default;

const BakeTimings& GpuBaker::lastTimings() const {
    return impl_->timings;
}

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

constexpr uint32_t kMaxBatch = 128; // steps per submission at most (estimateSteps clamps)

/// Runs one bake on prepared buffers.
class GpuBakeRun {
public:
    GpuBakeRun(const GpuContext& ctx, const GpuPipelines& pl, GpuBakeBuffers& buf,
               vk::OneShot& oneShot, GpuTimer& timer, BakeTimings& timings, const TamSpec& spec)
        : ctx_(ctx), pl_(pl), buf_(buf), oneShot_(oneShot), timer_(timer), timings_(timings),
          spec_(spec) {}

    Result<void> clear() {
        return submit([&](VkCommandBuffer cmd) { buf_.recordClear(ctx_, cmd); });
    }

    /// Fills cell (tone, level) and returns its final state.
    Result<CellState> fillCell(const CellParams& params) {
        std::memcpy(buf_.params.mapped(), &params, sizeof params);
        buf_.params.flush();
        CellState state{};
        for (bool first = true;; first = false) {
            // The first submission only starts the cell: whether it needs any step at all
            // is decided on the GPU, and the batch size is estimated from what it reports.
            const uint32_t batch = first ? 0 : estimateSteps(spec_, params, state);
            auto r = submit([&](VkCommandBuffer cmd) {
                ctx_.fn->vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
                                                 pl_.layout.get(), 0, 1, &buf_.set, 0, nullptr);
                if (first) {
                    ctx_.fn->vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
                                               pl_.beginCell.get());
                    ctx_.fn->vkCmdDispatch(cmd, 1, 1, 1);
                    vk::computeBarrier(*ctx_.fn, cmd);
                }
                for (uint32_t s = 0; s < batch; ++s)
                    recordStep(ctx_, pl_, cmd, spec_, params, timer_.enabled() ? &timer_ : nullptr);
                buf_.recordStateReadback(ctx_, cmd);
            });
            if (!r)
                return r.error();
            timings_.steps += batch;
            state = buf_.readState();
            if (state.done != 0u)
                return state;
            if (state.strokeCount + kMaxBatch >= buf_.strokeCapacity)
                return makeError("bake exceeded its stroke capacity of " +
                                 std::to_string(buf_.strokeCapacity));
        }
    }

    Result<std::vector<std::array<uint32_t, 4>>> strokes(uint32_t from, uint32_t to) {
        auto r =
            submit([&](VkCommandBuffer cmd) { buf_.recordStrokeReadback(ctx_, cmd, from, to); });
        if (!r)
            return r.error();
        return buf_.readStrokes(from, to);
    }

    Result<std::vector<uint32_t>> images() {
        auto r = submit([&](VkCommandBuffer cmd) { buf_.recordImageReadback(ctx_, cmd); });
        if (!r)
            return r.error();
        return buf_.readImages();
    }

private:
    template <class Record> Result<void> submit(Record record) {
        auto cmd = oneShot_.begin();
        if (!cmd)
            return cmd.error();
        timer_.begin(*cmd);
        record(*cmd);
        if (auto r = oneShot_.submitAndWait(); !r)
            return r.error();
        timer_.collect(timings_);
        ++timings_.submissions;
        return {};
    }

    const GpuContext& ctx_;
    const GpuPipelines& pl_;
    GpuBakeBuffers& buf_;
    vk::OneShot& oneShot_;
    GpuTimer& timer_;
    BakeTimings& timings_;
    const TamSpec& spec_;
};

} // namespace

Result<Tam> GpuBaker::bake(const TamSpec& spec, const StrokeProfile& profile,
                           const ProgressCallback& progress, const GpuBakeOptions& options) {
    if (std::string problem = validate(spec); !problem.empty())
        return makeError(problem);
    if (profile.width == 0 || profile.height == 0 ||
        profile.darkness.size() != size_t(profile.width) * profile.height)
        return makeError("stroke profile is empty or malformed");
    const auto start = std::chrono::steady_clock::now();
    const GpuContext& ctx = impl_->ctx;
    impl_->timings = {};

    auto buffers = GpuBakeBuffers::create(ctx, impl_->pipelines, spec, makeTables(profile));
    if (!buffers)
        return buffers.error();
    auto oneShot = vk::OneShot::create(ctx.device, ctx.queue, ctx.queueFamily);
    if (!oneShot)
        return oneShot.error();
    auto timer =
        options.profile ? GpuTimer::create(ctx, kMaxBatch * 5 + 8) : Result<GpuTimer>(GpuTimer{});
    if (!timer)
        return timer.error();
    GpuBakeRun run(ctx, impl_->pipelines, *buffers, *oneShot, *timer, impl_->timings, spec);
    if (auto r = run.clear(); !r)
        return r.error();

    Tam tam = makeEmptyTam(spec);
    tam.device = ctx.deviceName;
    const uint32_t cells = spec.toneCount * spec.levelCount;
    uint32_t strokesSeen = 0;
    for (uint32_t tone = 0; tone < spec.toneCount; ++tone) {
        std::vector<uint32_t> added(spec.levelCount), steps(spec.levelCount);
        for (uint32_t level = 0; level < spec.levelCount; ++level) {
            auto state = run.fillCell(makeCellParams(spec, tone, level));
            if (!state)
                return state.error();
            added[level] = state->added;
            steps[level] = state->step;
            if (state->strokeCount > strokesSeen) {
                auto strokes = run.strokes(strokesSeen, state->strokeCount);
                if (!strokes)
                    return strokes.error();
                for (const auto& s : *strokes)
                    tam.strokes.push_back({s[0], s[1], s[2], s[3], tone, level});
                strokesSeen = state->strokeCount;
            }
            if (progress) {
                const uint32_t doneCells = tone * spec.levelCount + level + 1;
                progress({doneCells, cells, state->strokeCount, double(doneCells) / cells});
            }
        }
        // Snapshot the column: the working images become tone `tone` of the TAM.
        auto dark = run.images();
        if (!dark)
            return dark.error();
        for (uint32_t l = 0; l < spec.levelCount; ++l) {
            auto img = tam.image(tone, tam.mipOfLevel(l));
            const uint32_t* src = dark->data() + buffers->imageOffset[l];
            for (size_t i = 0; i < img.size(); ++i)
                img[i] = intensityOf(src[i] >> 16); // high half: darkness
        }
        reportTone(tam, tone, added, steps);
    }
    boxFilterSmallMips(tam);
    tam.bakeSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return tam;
}

} // namespace hatch::bake
