// GpuTimer: timestamps between the passes of recorded bake steps, summed per pass.
#pragma once

#include "gpu_resources.hpp"
#include "hatch/bake/gpu_baker.hpp"

#include <vector>

namespace hatch::bake::detail {

enum class BakePass { Control, Pyramid, Score, Select, Draw, End };

class GpuTimer {
public:
    /// Null timer (timestamps unsupported on the queue) when the device cannot time.
    static Result<GpuTimer> create(const GpuContext& ctx, uint32_t capacity);
    GpuTimer() = default;

    bool enabled() const { return static_cast<bool>(pool_); }
    /// Resets the queries of this batch; call once at the start of each command buffer.
    void begin(VkCommandBuffer cmd);
    void mark(VkCommandBuffer cmd, BakePass pass);
    /// After the batch completed: adds the measured intervals to `timings`.
    void collect(BakeTimings& timings);

private:
    const GpuContext* ctx_ = nullptr;
    vk::Unique<VkQueryPool> pool_;
    uint32_t capacity_ = 0;
    uint32_t used_ = 0;
    double periodNs_ = 1;
    std::vector<BakePass> passes_;
};

} // namespace hatch::bake::detail
