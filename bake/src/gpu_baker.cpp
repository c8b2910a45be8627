// GpuBaker: pipelines on the caller's device, bakes begun as jobs (bake_job.cpp), and the
// blocking bake() that drives a job to the end.
#include "hatch/bake/gpu_baker.hpp"

#include "bake_job_impl.hpp"
#include "bake_plan.hpp"

namespace hatch::bake {

using namespace detail;

GpuBaker::GpuBaker(std::shared_ptr<const Shared> shared) : shared_(std::move(shared)) {}
GpuBaker::GpuBaker(GpuBaker&&) noexcept = default;
GpuBaker& GpuBaker::operator=(GpuBaker&&) noexcept = default;
GpuBaker::~GpuBaker() = default;

const BakeTimings& GpuBaker::lastTimings() const {
    return timings_;
}

Result<GpuBaker> GpuBaker::create(const DeviceHandles& device) {
    auto ctx = GpuContext::create(device);
    if (!ctx)
        return ctx.error();
    auto pipelines = GpuPipelines::create(*ctx);
    if (!pipelines)
        return pipelines.error();
    auto shared = std::make_shared<Shared>();
    shared->ctx = std::move(*ctx);
    shared->pipelines = std::move(*pipelines);
    return GpuBaker(std::move(shared));
}

Result<BakeJob> GpuBaker::begin(const TamSpec& spec, const StrokeProfile& profile,
                                const GpuBakeOptions& options) const {
    if (std::string problem = validate(spec); !problem.empty())
        return makeError(problem);
    if (profile.width == 0 || profile.height == 0 ||
        profile.darkness.size() != size_t(profile.width) * profile.height)
        return makeError("stroke profile is empty or malformed");
    const GpuContext& ctx = shared_->ctx;
    const auto start = std::chrono::steady_clock::now();
    auto plan = slotPlan(ctx, shared_->pipelines, spec, options.subStepCandidates);
    auto buffers = GpuBakeBuffers::create(ctx, shared_->pipelines, spec, makeTables(profile),
                                          dispatchTemplates(plan.dispatches));
    if (!buffers)
        return buffers.error();
    auto impl = std::make_unique<BakeJob::Impl>(shared_, spec, options, std::move(*buffers),
                                                std::move(plan));
    impl->start = start;
    impl->queue = options.queue != VK_NULL_HANDLE ? options.queue : ctx.queue;
    impl->queueFamily = options.queue != VK_NULL_HANDLE ? options.queueFamily : ctx.queueFamily;
    auto status = vk::Buffer::create(ctx.memory, kJobRing * sizeof(BakeStatus),
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback);
    if (!status)
        return status.error();
    impl->status = std::move(*status);
    if (options.keepImage) {
        vk::ImageDesc desc;
        desc.format = VK_FORMAT_R8_UNORM;
        desc.width = desc.height = spec.finestSize;
        desc.mipLevels = mipCount(spec);
        desc.layers = spec.toneCount;
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                     VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        auto image = vk::Image::create(ctx.memory, desc);
        if (!image)
            return image.error();
        impl->image = std::move(*image);
    }
    return BakeJob(std::move(impl));
}

namespace {

/// With a progress callback, bake() splits the estimated work into this many pieces (two in
/// flight, so the GPU never waits for the CPU), and reports after each.
constexpr uint32_t kProgressPieces = 6;

} // namespace

Result<Tam> GpuBaker::bake(const TamSpec& spec, const StrokeProfile& profile,
                           const ProgressCallback& progress, const GpuBakeOptions& options) {
    timings_ = {};
    GpuBakeOptions jobOptions = options;
    jobOptions.keepImage = false;
    auto job = begin(spec, profile, jobOptions);
    if (!job)
        return job.error();
    // Pieces sized from the spec's estimate, then from what the GPU did so far: one piece of
    // everything without a callback, kProgressPieces with one. A piece past the estimate
    // goes alone, so the submissions stay few (at most 10 for every spec tried).
    const BakeSchedule schedule(spec);
    const uint32_t split = progress ? kProgressPieces : 1;
    const uint32_t pieceSlots = schedule.nextSlots(0, 0) / split + 1;
    uint32_t splitPieces = 0;
    uint32_t cellsReported = 0;
    while (!job->done()) {
        const bool splitting = splitPieces < split;
        if (splitting || job->idle()) {
            const uint32_t before = job->timings().pieces;
            const uint32_t slots =
                splitting ? pieceSlots
                          : schedule.nextSlots(job->progress().cellsDone, job->timings().steps);
            auto p = job->advance({slots});
            if (!p)
                return p.error();
            if (splitting && job->timings().pieces > before && ++splitPieces == 1 && split > 1)
                continue; // a second piece in flight before the first wait
        }
        if (auto w = job->wait(); !w)
            return w.error();
        const BakeProgress p = job->progress();
        if (progress && p.cellsDone > cellsReported) {
            cellsReported = p.cellsDone;
            progress(p);
        }
    }
    timings_ = job->timings();
    return job->takeResult();
}

} // namespace hatch::bake
