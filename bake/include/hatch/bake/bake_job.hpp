// BakeJob: a TAM bake the host schedules, made by GpuBaker::begin.
//
// The bake is GPU-driven. The parameters of every cell sit in a GPU buffer, and each *step
// slot* the job records starts with a one-invocation pass that decides on the GPU whether the
// current cell is done, begins the next one, snapshots a finished tone column into the
// output, and writes the group counts of the slot's indirect dispatches (pyramid → score →
// select → draw). Slots past the end of the bake dispatch zero groups. Strokes, per-cell
// results and the TAM's texels accumulate in GPU buffers and are read back once, at the end.
// So the CPU never waits between steps: it records slots, submits, and learns how far the
// GPU got from a small status block copied back after each piece of work.
//
// Two ways to drive a job (the first call of either fixes the mode):
//
//  * Own submissions: advance(budget) records up to budget.steps slots into one of the job's
//    command buffers and submits it to the job's queue (GpuBakeOptions::queue, or the
//    device's queue) with a fence. It never waits: it polls the fences of earlier work, and
//    when every slot in flight is taken it records nothing and returns. wait() blocks until
//    the oldest submission is done; finish() drives the job to the end and blocks.
//  * The host's command buffer: record(cmd, budget) records up to budget.steps slots into a
//    command buffer the host is recording and will submit itself (for example the frame's,
//    so a viewer keeps drawing while it bakes). `cmd` must be in the recording state,
//    outside a render pass, on a queue family with compute (the baker's), and the host must
//    submit the command buffers in the order they were recorded, to one queue. The job
//    binds its own compute pipelines, descriptor set and push constants: rebind yours
//    afterwards. Each recorded piece ends by setting a VkEvent that the job polls with
//    vkGetEventStatus, so it learns of completion without waiting and without the host's
//    fences. When the job has seen the last slot finish, one more record() call records the
//    read-back (and the image copy with keepImage); once that has run, done() is true.
//
// Sub-steps: one step at a 256 px level scores ~1000 candidates over the level and may cost
// more than a host's frame (about 0.1–0.3 s on lavapipe). A slot may therefore also be
// recorded split into subStepsPerStep() sub-steps (BakeBudget::subSteps): control, snapshot
// and the pyramid's REDUCE stages; its EXPAND stages; then scoring in candidate ranges of at
// most GpuBakeOptions::subStepCandidates, 128 (one indirect dispatch each, sized on the GPU from
// the cell's candidate count), the last with select and draw. Consecutive sub-steps may go into
// different pieces (frames); the step's state stays in the job's GPU buffers between them. Split
// and whole slots run the same passes on the same data in the same order (only scoring is cut into
// ranges, each candidate scored once), so the TAM is bit-identical whichever way, and in any mix,
// the slots are recorded. A `steps` budget while a slot is part-way first records the rest of that
// slot's sub-steps (counting as one of the steps).
//
// Cost: one slot is about 18 small commands; slots recorded past the end run no shader work.
// The default spec (16 tones, 256…16 px, 1000 candidates) takes 511 steps.
// GpuBakeOptions::profile times passes in own-submission mode only.
//
// Thread safety: a BakeJob is not internally synchronised. Call its members from one thread
// at a time (any thread). advance(), wait(), finish() and cancel() (own-submission mode)
// submit to or wait on the job's queue: Vulkan requires the host to synchronise access to a
// VkQueue, so make those calls on the thread that submits to that queue, or under the lock
// the host holds for it. record() touches no queue. Different jobs, and a job and its
// GpuBaker, may be used from different threads at the same time (each job owns its buffers,
// command pool, fences and events; pipelines are shared read-only). A job keeps what it
// needs of the baker alive, so it may outlive its GpuBaker; the VkDevice must outlive both.
#pragma once

#include "hatch/bake/baker.hpp"
#include "hatch/bake/tam_image.hpp"
#include "hatch/result.hpp"

#include <vulkan/vulkan.h>

#include <memory>

namespace hatch::bake {

/// Where a GPU bake spent its time (GPU timestamps when `profile` was requested).
struct BakeTimings {
    double pyramidSeconds = 0; ///< weight maps (Gaussian pyramids) of the receiving levels
    double scoreSeconds = 0;   ///< scoring every candidate
    double selectSeconds = 0;  ///< choosing the best candidate
    double drawSeconds = 0;    ///< drawing it into the receiving levels
    double controlSeconds = 0; ///< the GPU's own scheduling: control pass and column snapshots
    uint32_t steps = 0;        ///< step slots that ran a step (strokes and rejected steps)
    uint32_t slots = 0;        ///< step slots begun (those past the end do nothing)
    uint32_t subSteps = 0;     ///< sub-steps recorded (a whole slot counts subStepsPerStep())
    uint32_t submissions = 0;  ///< queue submissions by the job (0 in host-command-buffer mode)
    uint32_t pieces = 0;       ///< pieces of work recorded (submissions or host recordings)
};

/// How much work one advance() or record() call may record: `steps` whole step slots, or,
/// when `subSteps` is not 0, that many sub-steps instead (see "Sub-steps" above).
struct BakeBudget {
    uint32_t steps = 16;   ///< step slots to record (a slot runs at most one bake step)
    uint32_t subSteps = 0; ///< when not 0: sub-steps to record instead of `steps` slots
};

class BakeJob {
public:
    BakeJob(BakeJob&&) noexcept;
    BakeJob& operator=(BakeJob&&) noexcept;
    /// Same as cancel().
    ~BakeJob();

    /// Own-submission mode: polls earlier work, then records up to budget.steps slots (or,
    /// once the GPU finished, the read-back) and submits them without waiting. Records
    /// nothing when every command buffer is in flight or the job is done.
    Result<BakeProgress> advance(const BakeBudget& budget = {});

    /// Host-command-buffer mode: records up to budget.steps slots (or the read-back, see
    /// above) into `cmd`, which the host submits. Records nothing when the job is done or
    /// has 8 pieces in flight that it has not yet seen complete.
    Result<BakeProgress> record(VkCommandBuffer cmd, const BakeBudget& budget = {});

    /// Own-submission mode: blocks until the oldest submission in flight completes (returns
    /// at once when none is). Host mode: an error (the job cannot wait on the host's
    /// submissions).
    Result<void> wait();

    /// What the job has seen complete: cells done, strokes, fraction (0…1, estimated from
    /// the spec, 1 only once done()). Does not poll: advance()/record() do.
    BakeProgress progress() const;

    /// True once the result can be taken: every cell is baked, read back, and (keepImage)
    /// copied into the TAM image.
    bool done() const;

    /// True when no recorded work is pending as far as the job knows (host mode: every
    /// recorded piece has been seen complete).
    bool idle() const;

    /// Stops the bake and releases every Vulkan object and allocation of the job; after it
    /// the job is empty (done() false, finish() an error). Own-submission mode waits for the
    /// job's submissions in flight first. Host mode: the host must make sure that no
    /// command buffer with the job's commands is still pending (wait for its fence, or
    /// never submit it) before calling cancel() or destroying the job.
    void cancel();

    /// Own-submission mode: drives the job to the end (advance + wait) and returns the TAM.
    /// Host mode: returns it once done(), else an error. The result is moved out.
    Result<Tam> finish();

    /// The TAM once done(), without waiting or recording; an error before.
    Result<Tam> takeResult();

    /// With GpuBakeOptions::keepImage: the TAM on the GPU once done() (null before, and
    /// after takeImage()). The job keeps owning it.
    const TamImage* image() const;
    /// Moves the TAM image out of the job (done() and keepImage), for the renderer to own.
    Result<TamImage> takeImage();

    /// Sub-steps a step slot splits into (BakeBudget::subSteps): 2 + the scoring ranges
    /// (10 for the default spec's 1000 candidates). 0 for an empty job.
    uint32_t subStepsPerStep() const;

    /// Steps, submissions, recorded slots so far (and pass times with profile).
    BakeTimings timings() const;

    struct Impl; ///< library internal
    explicit BakeJob(std::unique_ptr<Impl> impl);

private:
    std::unique_ptr<Impl> impl_;
};

} // namespace hatch::bake
