#include "live_rebake.hpp"

#include "hatch/bake/baker.hpp"
#include "hatch/bake/spec_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hatch::viewer {

namespace {

constexpr uint32_t kMaxAutoSteps = 64;
/// The bake's share of a frame that auto slicing aims for, relative to a frame without it.
constexpr double kTargetShare = 0.5;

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

} // namespace

LiveRebake::LiveRebake(const DeviceHandles& device, uint32_t framesInFlight)
    : device_(device), framesInFlight_(framesInFlight) {}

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
        auto baker = bake::GpuBaker::create(device_);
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
    msPerStep_ = 0;
    return {};
}

uint32_t LiveRebake::sliceSteps() const {
    if (fixedSteps_ > 0)
        return fixedSteps_;
    if (msPerStep_ <= 0 || baselineCount_ == 0)
        return 1;
    std::array<double, 16> sorted = baselineMs_;
    const uint32_t n = std::min<uint32_t>(baselineCount_, uint32_t(sorted.size()));
    std::sort(sorted.begin(), sorted.begin() + n);
    const double median = sorted[n / 2];
    const double steps = std::floor(kTargetShare * median / msPerStep_);
    return uint32_t(std::clamp(steps, 1.0, double(kMaxAutoSteps)));
}

void LiveRebake::observeGpuTime(uint64_t frameIndex, double gpuMs) {
    const uint32_t steps = stepsOfFrame_[frameIndex % stepsOfFrame_.size()];
    if (steps == 0) {
        if (!job_) { // a frame without a bake: the baseline
            baselineMs_[baselineCount_ % baselineMs_.size()] = gpuMs;
            ++baselineCount_;
        }
        return;
    }
    if (baselineCount_ == 0)
        return;
    std::array<double, 16> sorted = baselineMs_;
    const uint32_t n = std::min<uint32_t>(baselineCount_, uint32_t(sorted.size()));
    std::sort(sorted.begin(), sorted.begin() + n);
    const double perStep = std::max(0.0, gpuMs - sorted[n / 2]) / steps;
    msPerStep_ = msPerStep_ <= 0 ? perStep : 0.7 * msPerStep_ + 0.3 * perStep;
    if (msPerStep_ <= 0)
        msPerStep_ = 1e-3;
}

void LiveRebake::releaseFinished(uint64_t frameIndex) {
    std::erase_if(retired_,
                  [&](const Retired& r) { return r.frame + framesInFlight_ <= frameIndex; });
}

Result<bool> LiveRebake::record(VkCommandBuffer cmd, ViewerScene& scene, uint64_t frameIndex) {
    releaseFinished(frameIndex);
    uint32_t& stepsThisFrame = stepsOfFrame_[frameIndex % stepsOfFrame_.size()];
    stepsThisFrame = 0;
    report_.running = job_.has_value();
    if (!job_)
        return false;
    if (startFrame_ == UINT64_MAX)
        startFrame_ = frameIndex;
    const uint32_t before = job_->timings().slots;
    const uint32_t budget = sliceSteps();
    auto progress = job_->record(cmd, bake::BakeBudget{budget});
    if (!progress) {
        report_.error = progress.error().message;
        return progress.error();
    }
    stepsThisFrame = job_->timings().slots - before;
    report_.progress = *progress;
    report_.stepsPerFrame = budget;
    if (!job_->done())
        return false;

    auto image = job_->takeImage();
    if (!image)
        return image.error();
    auto tam = job_->takeResult();
    if (!tam)
        return tam.error();
    if (tamIndex_ >= scene.tams.size())
        return makeError(ErrorCode::InvalidState, "the re-baked TAM's slot is gone");
    SceneTam& target = scene.tams[tamIndex_];
    if (auto swapped = scene.renderer.updateTam(cmd, target.id, sourceOf(*image)); !swapped)
        return swapped.error();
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
    return true;
}

} // namespace hatch::viewer
