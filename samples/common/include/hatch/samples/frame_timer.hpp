// FrameTimer: GPU time between two timestamps in a command buffer, for the benchmarks.
#pragma once

#include "hatch/device.hpp"
#include "hatch/result.hpp"

#include <memory>

namespace hatch::samples {

class FrameTimer {
public:
    static Result<FrameTimer> create(const DeviceHandles& device);
    FrameTimer(FrameTimer&&) noexcept;
    FrameTimer& operator=(FrameTimer&&) noexcept;
    ~FrameTimer();

    /// Resets the queries and writes the first timestamp (top of pipe).
    void begin(VkCommandBuffer cmd) const;
    /// Writes the second timestamp (bottom of pipe).
    void end(VkCommandBuffer cmd) const;
    /// Milliseconds between the two, once the command buffer has executed (waits for them).
    double milliseconds() const;

private:
    struct Impl;
    explicit FrameTimer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace hatch::samples
