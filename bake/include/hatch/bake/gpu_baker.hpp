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

class GpuBaker {
public:
    /// Creates pipelines on the caller's device. The queue must support compute.
    static Result<GpuBaker> create(const DeviceHandles& device);

    GpuBaker(GpuBaker&&) noexcept;
    GpuBaker& operator=(GpuBaker&&) noexcept;
    ~GpuBaker();

    /// Bakes `spec` and returns the TAM on the CPU. Submits to the device's queue and waits.
    Result<Tam> bake(const TamSpec& spec, const StrokeProfile& profile,
                     const ProgressCallback& progress = {});

private:
    struct Impl;
    explicit GpuBaker(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace hatch::bake
