// GpuBaker: bakes a TAM with Vulkan compute on the caller's device.
//
// Every step scores all candidates in one dispatch, selects the best on the GPU and draws it
// into the current level and every finer level of the column. The CPU reads back only once
// per batch of steps (never per stroke). Output equals bakeCpu() exactly.
#pragma once

#include "hatch/bake/baker.hpp"
#include "hatch/device.hpp"
#include "hatch/result.hpp"

#include <memory>

namespace hatch::bake {

/// Where a GPU bake spent its time (GPU timestamps when `profile` was requested).
struct BakeTimings {
    double pyramidSeconds = 0; ///< weight maps (Gaussian pyramids) of the receiving levels
    double scoreSeconds = 0;   ///< scoring every candidate
    double selectSeconds = 0;  ///< choosing the best candidate
    double drawSeconds = 0;    ///< drawing it into the receiving levels
    uint32_t steps = 0;        ///< steps recorded (including no-op steps past a cell's end)
    uint32_t submissions = 0;  ///< queue submissions (the CPU waits on each)
};

struct GpuBakeOptions {
    bool profile = false; ///< time each pass with GPU timestamps (slower: one query per pass)
};

class GpuBaker {
public:
    /// Creates pipelines on the caller's device. The queue must support compute.
    static Result<GpuBaker> create(const DeviceHandles& device);

    GpuBaker(GpuBaker&&) noexcept;
    GpuBaker& operator=(GpuBaker&&) noexcept;
    ~GpuBaker();

    /// Bakes `spec` and returns the TAM on the CPU. Submits to the device's queue and waits.
    Result<Tam> bake(const TamSpec& spec, const StrokeProfile& profile,
                     const ProgressCallback& progress = {}, const GpuBakeOptions& options = {});

    /// Timings of the last bake (steps and submissions always; pass times when profiled).
    const BakeTimings& lastTimings() const;

private:
    struct Impl;
    explicit GpuBaker(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace hatch::bake
