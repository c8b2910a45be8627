// LiveRebake: a TAM re-baked on the GPU while the viewer keeps drawing. The bake is a BakeJob in
// host-command-buffer mode: each frame records a slice of it (a few step slots) into the frame's
// command buffer before the render pass, so frames keep coming with the old TAM. When the job is
// done its TAM image is packed into the renderer under the old TamId in that same command buffer
// (Renderer::updateTam(cmd, id, TamImageSource): no CPU round trip), and the CPU copy (for
// exports and the cell view) replaces the scene's.
//
// The slice is sized from the frame times: with `stepsPerFrame` 0 (auto) the job gets as many
// sub-steps a frame (BakeBudget::subSteps: a step slot split into its pyramid halves and
// candidate ranges, BakeJob::subStepsPerStep() of them, 10 for the default spec) as keep the
// bake's share of a frame's GPU time near 30 % of the frame time of frames without a bake (the
// issue's target is a longest frame at most 2× the median one); at least one. A whole step at
// the finest level costs more than a frame on lavapipe, one sub-step of it a fraction. The
// cost of a sub-step is estimated per TAM level (the cells of a tone column go from the
// coarsest level to the finest) from decayed sums of the slices' own GPU time (timestamps
// around the slice; the frame's GPU time over the median where there are none) and of their
// sub-steps, so that a busier render is not taken for bake work and the noise of single
// frames averages out; a level not seen yet is taken to cost as much as the nearest seen one
// (a coarse cell's strokes are scored and drawn in every finer level too). Since the frames in
// flight may already have moved the bake on, a slice is sized for the dearest level from the
// current one to the finest. The slice grows by at most a quarter from one frame to the next,
// and halves after a slice that took more than twice the target share of the median frame. A
// fixed `stepsPerFrame` records that many whole step slots.
//
// The swap: SwapPath::Device packs the job's TAM image on the GPU in the frame's command buffer
// (updateTam(cmd, …)). SwapPath::Upload instead uploads the TAM the job read back
// (updateTam(id, TamTexture), between frames): on lavapipe the device packing of the default
// 256 px × 16-tone TAM takes about a second of GPU time in one frame, the upload about 25 ms.
// Auto picks Upload on CPU devices (VK_PHYSICAL_DEVICE_TYPE_CPU), Device elsewhere. Both give
// the renderer the same texels.
//
// The GpuBaker (pipelines) is created on a thread of its own when the LiveRebake is made, so
// the first re-bake does not stall a frame compiling them.
//
// Starting a bake while one runs, and cancelling, need the job's recorded commands to be done:
// they are requests the viewer applies between frames after waiting for its frames in flight
// (needsIdle / applyRequests).
#pragma once

#include "viewer_scene.hpp"

#include "hatch/bake/bake_job.hpp"
#include "hatch/bake/gpu_baker.hpp"
#include "hatch/bake/tam_spec.hpp"
#include "hatch/device.hpp"
#include "hatch/result.hpp"

#include <array>
#include <chrono>
#include <cstdint>
#include <future>
#include <optional>
#include <string>
#include <vector>

namespace hatch::viewer {

/// How a finished re-bake's TAM goes into the renderer (see above).
enum class SwapPath { Auto, Device, Upload };

/// What the UI and the --stats summary show about re-bakes.
struct RebakeReport {
    bool running = false;
    bake::BakeProgress progress;
    uint32_t stepsPerFrame = 0;    ///< the last frame's slice in whole steps (fixed slicing)
    uint32_t subStepsPerFrame = 0; ///< the last frame's slice in sub-steps (auto slicing)
    uint32_t subStepsPerStep = 0;  ///< sub-steps of one step slot of the job
    uint32_t sliceLevel = 0;       ///< the TAM level the last frame's slice started at
    uint32_t completed = 0;        ///< re-bakes swapped in so far
    double lastSeconds = 0;        ///< the last completed re-bake, start to swap, wall clock
    uint64_t lastFrames = 0;       ///< frames it ran over
    uint32_t lastSteps = 0;        ///< bake steps it ran
    std::string lastSpecText;      ///< bake::specToText of the last swapped-in spec
    std::string error;             ///< the last failure (empty: none)
    bool uploadSwap = false;       ///< the last swap went through SwapPath::Upload
};

class LiveRebake {
public:
    LiveRebake(const DeviceHandles& device, uint32_t framesInFlight);
    /// Waits for the baker's creation, if it still runs.
    ~LiveRebake();
    LiveRebake(const LiveRebake&) = delete;
    LiveRebake& operator=(const LiveRebake&) = delete;

    /// Asks for a re-bake of `spec` replacing scene.tams[tamIndex] (a job in flight is
    /// cancelled first). Checks the spec (bake::validate, the stroke profile) at once.
    Result<void> requestStart(const bake::TamSpec& spec, size_t tamIndex);
    /// Asks to stop the bake in flight; the old TAM stays.
    void requestCancel();

    /// True when a request needs the frames in flight to be finished first.
    bool needsIdle() const;
    /// Applies the requests; call after waiting for every frame in flight.
    Result<void> applyRequests();

    /// Frame `frameIndex`, before its render pass: records a slice of the job into `cmd` and,
    /// once the job is done and the swap path is Device, swaps the TAM into `scene` (renderer
    /// and CPU copy). Returns true on the frame that swapped. The host must have waited for
    /// frame frameIndex - framesInFlight.
    Result<bool> record(VkCommandBuffer cmd, ViewerScene& scene, uint64_t frameIndex);
    /// Between frames (no command buffer recording): the Upload swap of a job that is done.
    /// Returns true when it swapped.
    Result<bool> swapBetweenFrames(ViewerScene& scene, uint64_t frameIndex);
    void setSwapPath(SwapPath path) { swapPath_ = path; }

    /// The GPU time of an earlier frame (GpuTimer), and of its slice of the bake when known
    /// (timestamps around record()), to size the slices.
    void observeGpuTime(uint64_t frameIndex, double gpuMs, std::optional<double> sliceMs);

    bool running() const { return job_.has_value(); }
    /// 0: auto; else this many step slots each frame.
    void setStepsPerFrame(uint32_t steps) { fixedSteps_ = steps; }
    uint32_t fixedStepsPerFrame() const { return fixedSteps_; }
    const RebakeReport& report() const { return report_; }

private:
    /// Auto slicing: the sub-steps to record this frame.
    uint32_t sliceSubSteps();
    double baselineMedian() const;
    /// The estimated GPU time of one sub-step at TAM level `level` (0 when nothing is known).
    double subStepCost(uint32_t level) const;
    uint32_t currentLevel() const;
    bool uploadSwap() const;
    Result<void> finishSwap(ViewerScene& scene, uint64_t frameIndex, VkCommandBuffer cmd);
    void releaseFinished(uint64_t frameIndex);

    DeviceHandles device_;
    uint32_t framesInFlight_;
    std::future<Result<bake::GpuBaker>> bakerCreation_; ///< started by the constructor
    std::optional<bake::GpuBaker> baker_;
    std::optional<bake::BakeJob> job_;
    bake::TamSpec spec_;
    size_t tamIndex_ = 0;
    std::chrono::steady_clock::time_point started_{};
    uint64_t startFrame_ = 0;

    struct Request {
        bake::TamSpec spec;
        bake::StrokeProfile profile;
        size_t tamIndex = 0;
    };
    std::optional<Request> startRequest_;
    bool cancelRequest_ = false;

    /// TAM images handed to updateTam, kept until the frame that read them has finished.
    struct Retired {
        bake::TamImage image;
        std::optional<bake::BakeJob> job; ///< finished: kept with its image to be safe
        uint64_t frame = 0;
    };
    std::vector<Retired> retired_;

    // Slice sizing: the sub-steps recorded in recent frames, the level they baked, the GPU
    // times.
    std::array<uint32_t, 8> subStepsOfFrame_{};
    std::array<uint32_t, 8> levelOfFrame_{};
    std::array<double, 16> baselineMs_{};
    uint32_t baselineCount_ = 0;
    /// Per TAM level of the job's spec, decayed sums over the frames that baked there: GPU time
    /// over the median without a bake, and sub-steps (0: the level was not seen yet).
    std::vector<double> extraMsOfLevel_, subStepsOfLevel_;
    uint32_t lastSlice_ = 0;
    bool overshoot_ = false; ///< a frame seen since the last slice took far over its budget
    uint32_t fixedSteps_ = 0;
    SwapPath swapPath_ = SwapPath::Auto;
    bool cpuDevice_ = false;
    RebakeReport report_;
};

} // namespace hatch::viewer
