// The state of one BakeJob: its buffers, the ring of pieces of work in flight, and what the
// job has seen of the GPU's progress.
#pragma once

#include "bake_schedule.hpp"
#include "gpu_baker_shared.hpp"
#include "gpu_step.hpp"
#include "gpu_timer.hpp"
#include "hatch/bake/bake_job.hpp"
#include "tam_image_impl.hpp"

#include <array>
#include <chrono>
#include <deque>
#include <memory>
#include <optional>

namespace hatch::bake {

/// Pieces of work a job may have in flight (status slots, fences or events).
inline constexpr uint32_t kJobRing = 8;
/// Own-submission mode keeps at most this many submissions in flight.
inline constexpr uint32_t kOwnInFlight = 2;

struct BakeJob::Impl {
    enum class Mode { Unset, Own, Host };

    /// One entry of the ring: what a piece of work needs until the job saw it complete.
    struct Piece {
        VkCommandBuffer cmd = VK_NULL_HANDLE; // own mode (freed with the pool)
        vk::Unique<VkFence> fence;            // own mode
        detail::JobEvent event;               // host mode
        std::optional<detail::GpuTimer> timer;
        uint32_t slots = 0;    // whole slots, or sub-steps when subSteps
        bool subSteps = false; // recorded as sub-steps of split slots
        bool publish = false;
        bool busy = false;
    };

    std::shared_ptr<const GpuBaker::Shared> shared;
    TamSpec spec;
    GpuBakeOptions options;
    detail::GpuBakeBuffers buffers;
    detail::SlotPlan plan;
    detail::BakeSchedule schedule;
    std::optional<vk::Image> image; // keepImage
    vk::Buffer status;              // kJobRing BakeStatus slots, host-visible
    vk::Buffer readback;            // texels, cell results and strokes, made at publish
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    vk::Unique<VkCommandPool> pool; // own mode
    std::array<Piece, kJobRing> ring;
    std::deque<uint32_t> inFlight; // ring indices in recording order
    Mode mode = Mode::Unset;
    bool cleared = false;          // the first piece (with the clear) was recorded
    bool finishedSeen = false;     // a status showed every cell done
    bool publishRecorded = false;  // the read-back was recorded
    bool published = false;        // ... and seen complete
    uint32_t nextSubStep = 0;      // the next sub-step of the current slot (0: a new slot)
    uint32_t publishedStrokes = 0; // strokes copied by the read-back
    detail::BakeStatus last{};     // the newest status seen
    BakeTimings timings;
    std::optional<Tam> result;
    std::optional<TamImage> finishedImage;
    std::chrono::steady_clock::time_point start;

    Impl(std::shared_ptr<const GpuBaker::Shared> s, const TamSpec& sp, const GpuBakeOptions& o,
         detail::GpuBakeBuffers b, detail::SlotPlan pl)
        : shared(std::move(s)), spec(sp), options(o), buffers(std::move(b)), plan(std::move(pl)),
          schedule(sp) {}

    const detail::GpuContext& ctx() const { return shared->ctx; }

    Result<void> useMode(Mode wanted);
    Result<uint32_t> freePiece();
    /// Records the next piece (the budget's slots or sub-steps, or the read-back once the GPU
    /// finished) into `cmd`.
    Result<void> recordPiece(VkCommandBuffer cmd, uint32_t ring, const BakeBudget& budget);
    /// Records the piece's step work: first the rest of a slot begun in sub-steps, then whole
    /// slots, or sub-steps alone.
    void recordWork(VkCommandBuffer cmd, const BakeBudget& budget, detail::GpuTimer* timer);
    /// Allocates the read-back buffer for the strokes the GPU reported.
    Result<void> prepareReadback();
    void recordPublish(VkCommandBuffer cmd);
    /// Takes in every piece seen complete, oldest first. Never waits.
    Result<void> poll();
    Result<void> completePiece(uint32_t ring);
    Result<void> assembleResult();
    BakeProgress progress() const;
    void release();
};

} // namespace hatch::bake
