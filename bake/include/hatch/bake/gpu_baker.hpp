// GpuBaker: bakes a TAM with Vulkan compute on the caller's device.
//
// Every step scores all candidates in one dispatch, selects the best on the GPU and draws it
// into the current level and every finer level of the column. The bake is GPU-driven (see
// bake_job.hpp): the GPU moves from cell to cell itself, and the CPU reads back once at the
// end. The default spec bakes in a handful of queue submissions. Output equals bakeCpu()
// exactly.
#pragma once

#include "hatch/bake/bake_job.hpp"
#include "hatch/bake/baker.hpp"
#include "hatch/device.hpp"
#include "hatch/result.hpp"

#include <memory>

namespace hatch::bake {

struct GpuBakeOptions {
    bool profile = false; ///< time each pass with GPU timestamps (slower: one query per pass)
    /// Keep the finished TAM as a GPU image (BakeJob::image / takeImage). bake() ignores it.
    bool keepImage = false;
    /// Release the TAM image to this queue family at the end (VK_QUEUE_FAMILY_IGNORED: no
    /// ownership transfer; use it when the renderer's family differs from the bake's).
    uint32_t imageQueueFamily = VK_QUEUE_FAMILY_IGNORED;
    /// Own-submission mode: submit to this queue instead of the device's (for example a
    /// second compute queue, so the bake does not queue behind frames). Its family must
    /// support compute. VK_NULL_HANDLE: DeviceHandles::queue.
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0; ///< family of `queue` (used only when `queue` is set)
    /// Candidates one scoring sub-step of a split step slot covers at most (BakeBudget::
    /// subSteps, bake_job.hpp), rounded up to a workgroup's candidates; the ranges are capped
    /// by the slot's dispatch room. Only changes how finely a step divides, never the TAM.
    uint32_t subStepCandidates = 128;
};

class GpuBaker {
public:
    /// Creates pipelines on the caller's device. The queue must support compute.
    static Result<GpuBaker> create(const DeviceHandles& device);

    GpuBaker(GpuBaker&&) noexcept;
    GpuBaker& operator=(GpuBaker&&) noexcept;
    ~GpuBaker();

    /// Starts a bake of `spec` as a job the host advances (bake_job.hpp). Creates the job's
    /// buffers; records and submits nothing yet.
    Result<BakeJob> begin(const TamSpec& spec, const StrokeProfile& profile,
                          const GpuBakeOptions& options = {}) const;

    /// Bakes `spec` and returns the TAM on the CPU: a job driven with advance() and wait()
    /// on the options' queue (default: the device's). Blocks; `progress` is called after each
    /// submission completes.
    Result<Tam> bake(const TamSpec& spec, const StrokeProfile& profile,
                     const ProgressCallback& progress = {}, const GpuBakeOptions& options = {});

    /// Timings of the last bake() (steps and submissions always; pass times when profiled).
    const BakeTimings& lastTimings() const;

    struct Shared; ///< device context and pipelines, shared with the jobs (library internal)

private:
    explicit GpuBaker(std::shared_ptr<const Shared> shared);
    std::shared_ptr<const Shared> shared_;
    BakeTimings timings_;
};

} // namespace hatch::bake
