#include "live_rebake.hpp"

#include "hatch/bake/baker.hpp"
#include "hatch/bake/spec_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hatch::viewer {

namespace {

/// Auto slicing records at most this many whole steps' worth of sub-steps a frame.
constexpr uint32_t kMaxAutoSteps = 64;
/// The bake's share of a frame that auto slicing aims for, relative to a frame without it
/// (below 1: the per-step estimates lag by the frames in flight, and steps vary).
constexpr double kTargetShare = 0.3;
/// Weight of the older frames in the per-level sums of extra GPU time and sub-steps.
constexpr double kDecay = 0.75;
/// A slice that takes more than this share of the median frame without a bake halves the
/// next slice at once (the estimates catch up only over a few frames).
constexpr double kOvershootShare = 2.0 * kTargetShare;

double seconds(std::chrono::steady_clock::duration d) {
    return std::chrono::duration<double>(d).count();
}

TamImageSource sourceOf(const bake::TamImage& image) {
    TamImageSource source;
    source.view = image.view();
    source.size = image.size();
    source.layers = image.layerCount();
    source.mipLevels = image.mipCount();
    source.layout = image.state().layout;
    source.stage = image.state().stage;
    source.access = image.state().access;
    return source;
}

bool isCpuDevice(VkPhysicalDevice physical) {
    VkPhysicalDeviceProperties properties{};
    vkGetPhysicalDeviceProperties(physical, &properties);
    return properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

} // namespace

LiveRebake::LiveRebake(const DeviceHandles& device, uint32_t framesInFlight)
    : device_(device), framesInFlight_(framesInFlight),
      bakerCreation_(
          std::async(std::launch::async, [device] { return bake::GpuBaker::create(device); })),
      cpuDevice_(isCpuDevice(device.physicalDevice)) {}

LiveRebake::~LiveRebake() {
    if (bakerCreation_.valid())
        bakerCreation_.wait();
}

Result<void> LiveRebake::requestStart(const bake::TamSpec& spec, size_t tamIndex) {
    if (const std::string problem = bake::validate(spec); !problem.empty())
        return makeError("TAM spec: " + problem);
    auto profile = bake::resolveProfile(spec);
    if (!profile)
        return profile.error();
    startRequest_ = Request{spec, std::move(*profile), tamIndex};
    cancelRequest_ = false;
    report_.error.clear();
    return {};
}

void LiveRebake::requestCancel() {
    startRequest_.reset();
    cancelRequest_ = job_.has_value();
}

bool LiveRebake::needsIdle() const {
    return (cancelRequest_ || startRequest_) && job_.has_value();
}

Result<void> LiveRebake::applyRequests() {
    if (cancelRequest_ || (startRequest_ && job_)) {
        job_->cancel(); // the viewer waited for its frames: none of the job's commands is pending
        job_.reset();
        cancelRequest_ = false;
    }
    if (!startRequest_)
        return {};
    Request request = std::move(*startRequest_);
    startRequest_.reset();
    if (!baker_) {
        if (!bakerCreation_.valid())
            return makeError(ErrorCode::InvalidState, "the GPU baker could not be created");
        Result<bake::GpuBaker> baker = bakerCreation_.get(); // made at start-up, on its thread
        if (!baker)
            return baker.error();
        baker_.emplace(std::move(*baker));
    }
    bake::GpuBakeOptions options;
    options.keepImage = true; // the TAM stays on the device for updateTam(cmd, …)
    auto job = baker_->begin(request.spec, request.profile, options);
    if (!job)
        return job.error();
    job_.emplace(std::move(*job));
    spec_ = request.spec;
    tamIndex_ = request.tamIndex;
    started_ = std::chrono::steady_clock::now();
    startFrame_ = UINT64_MAX; // set by the first frame that records a slice
    extraMsOfLevel_.assign(spec_.levelCount, 0.0);
    subStepsOfLevel_.assign(spec_.levelCount, 0.0);
    lastSlice_ = 0;
    overshoot_ = false;
    report_.subStepsPerStep = job_->subStepsPerStep();
    return {};
}

double LiveRebake::baselineMedian() const {
    std::array<double, 16> sorted = baselineMs_;
    const uint32_t n = std::min<uint32_t>(baselineCount_, uint32_t(sorted.size()));
    if (n == 0)
        return 0;
    std::sort(sorted.begin(), sorted.begin() + n);
    return sorted[n / 2];
}

uint32_t LiveRebake::currentLevel() const {
    const uint32_t levels = std::max(spec_.levelCount, 1u);
    return report_.progress.cellsDone % levels; // a tone column's cells: coarsest to finest
}

double LiveRebake::subStepCost(uint32_t level) const {
    auto known = [&](uint32_t l) { return l < subStepsOfLevel_.size() && subStepsOfLevel_[l] > 0; };
    // Sums over frames, not an average of per-frame ratios: a frame of one sub-step is mostly
    // the noise of the frame time, which the sums average out. At least 0.01 ms.
    auto cost = [&](uint32_t l) {
        return std::max(0.01, extraMsOfLevel_[l] / subStepsOfLevel_[l]);
    };
    if (known(level))
        return cost(level);
    // A level not seen yet: as the nearest seen one (a cell's strokes are scored and drawn in
    // every finer level too, so a step at a coarse level costs about as much as at the finest).
    for (uint32_t d = 1; d < subStepsOfLevel_.size(); ++d) {
        if (level >= d && known(level - d))
            return cost(level - d);
        if (known(level + d))
            return cost(level + d);
    }
    return 0;
}

uint32_t LiveRebake::sliceSubSteps() {
    // The GPU runs this frame's sub-steps after those of the frames still in flight, which the
    // job has not seen yet: they may have moved on to a finer level. So the slice is sized for
    // the dearest level from the one seen up to the finest (a column's cells go coarse to fine).
    // (Sizing for every level at the finest, where the next column's dearer coarse cells may
    // already run, and shrinking the slice to the room a slower render leaves, were measured
    // and made the longest frame longer: docs/viewer.md.)
    double cost = 0;
    for (uint32_t level = currentLevel(); level < subStepsOfLevel_.size(); ++level)
        cost = std::max(cost, subStepCost(level));
    const double median = baselineMedian();
    uint32_t slice = 1;
    if (median > 0 && cost > 0) {
        const double most = double(kMaxAutoSteps) * std::max(job_->subStepsPerStep(), 1u);
        slice = uint32_t(std::clamp(std::floor(kTargetShare * median / cost), 1.0, most));
    }
    // The estimates lag by the frames in flight and a low one would jump the slice: it grows
    // by at most a quarter from one frame to the next, and a frame that overshot halves it.
    slice = std::min(slice, lastSlice_ + lastSlice_ / 4 + 1);
    if (overshoot_)
        slice = std::min(slice, std::max(lastSlice_ / 2, 1u));
    overshoot_ = false;
    lastSlice_ = slice;
    return slice;
}

void LiveRebake::observeGpuTime(uint64_t frameIndex, double gpuMs, std::optional<double> sliceMs) {
    const size_t ring = frameIndex % subStepsOfFrame_.size();
    const uint32_t subSteps = subStepsOfFrame_[ring];
    if (subSteps == 0) {
        if (!job_) { // a frame without a bake: the baseline
            baselineMs_[baselineCount_ % baselineMs_.size()] = gpuMs;
            ++baselineCount_;
        }
        return;
    }
    const double median = baselineMedian();
    const uint32_t level = levelOfFrame_[ring];
    if (median <= 0 || level >= subStepsOfLevel_.size())
        return;
    const double extra = sliceMs ? *sliceMs : gpuMs - median;
    extraMsOfLevel_[level] = kDecay * extraMsOfLevel_[level] + extra;
    subStepsOfLevel_[level] = kDecay * subStepsOfLevel_[level] + double(subSteps);
    if (extra > kOvershootShare * median)
        overshoot_ = true;
}

void LiveRebake::releaseFinished(uint64_t frameIndex) {
    std::erase_if(retired_,
                  [&](const Retired& r) { return r.frame + framesInFlight_ <= frameIndex; });
}

bool LiveRebake::uploadSwap() const {
    return swapPath_ == SwapPath::Upload || (swapPath_ == SwapPath::Auto && cpuDevice_);
}

Result<void> LiveRebake::finishSwap(ViewerScene& scene, uint64_t frameIndex, VkCommandBuffer cmd) {
    auto image = job_->takeImage();
    if (!image)
        return image.error();
    auto tam = job_->takeResult();
    if (!tam)
        return tam.error();
    if (tamIndex_ >= scene.tams.size())
        return makeError(ErrorCode::InvalidState, "the re-baked TAM's slot is gone");
    SceneTam& target = scene.tams[tamIndex_];
    const bool upload = cmd == VK_NULL_HANDLE;
    if (upload) {
        if (auto swapped = scene.renderer.updateTam(target.id, bake::toTamTexture(*tam)); !swapped)
            return swapped.error();
    } else if (auto swapped = scene.renderer.updateTam(cmd, target.id, sourceOf(*image));
               !swapped) {
        return swapped.error();
    }
    const double took = seconds(std::chrono::steady_clock::now() - started_);
    report_.lastSteps = job_->timings().steps;
    // The image must outlive this frame's commands; so must the job's, should it have recorded
    // a slot after the last one the GPU needed (done() says the read-back ran, not that every
    // piece was seen).
    retired_.push_back({std::move(*image), std::move(job_), frameIndex});
    job_.reset();
    char text[96];
    std::snprintf(text, sizeof text, "re-baked live in %.2f s", took);
    target.source = text;
    target.tam = std::move(*tam);
    report_.running = false;
    report_.completed += 1;
    report_.lastSeconds = took;
    report_.lastFrames = frameIndex - startFrame_ + 1;
    report_.lastSpecText = bake::specToText(spec_);
    report_.uploadSwap = upload;
    return {};
}

Result<bool> LiveRebake::swapBetweenFrames(ViewerScene& scene, uint64_t frameIndex) {
    if (!job_ || !job_->done() || !uploadSwap())
        return false;
    if (auto swapped = finishSwap(scene, frameIndex, VK_NULL_HANDLE); !swapped)
        return swapped.error();
    return true;
}

Result<bool> LiveRebake::record(VkCommandBuffer cmd, ViewerScene& scene, uint64_t frameIndex) {
    releaseFinished(frameIndex);
    const size_t ring = frameIndex % subStepsOfFrame_.size();
    subStepsOfFrame_[ring] = 0;
    report_.running = job_.has_value();
    if (!job_)
        return false;
    if (startFrame_ == UINT64_MAX)
        startFrame_ = frameIndex;
    levelOfFrame_[ring] = currentLevel();
    const uint32_t before = job_->timings().subSteps;
    const bake::BakeBudget budget =
        fixedSteps_ > 0 ? bake::BakeBudget{fixedSteps_, 0} : bake::BakeBudget{0, sliceSubSteps()};
    auto progress = job_->record(cmd, budget);
    if (!progress) {
        report_.error = progress.error().message;
        return progress.error();
    }
    subStepsOfFrame_[ring] = job_->timings().subSteps - before;
    report_.progress = *progress;
    report_.stepsPerFrame = budget.steps;
    report_.subStepsPerFrame = budget.subSteps;
    report_.sliceLevel = levelOfFrame_[ring];
    if (!job_->done() || uploadSwap())
        return false; // an upload swap happens between frames (swapBetweenFrames)
    if (auto swapped = finishSwap(scene, frameIndex, cmd); !swapped)
        return swapped.error();
    return true;
}

} // namespace hatch::viewer
