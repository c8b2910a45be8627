// What a GpuBaker shares with the jobs it begins: the device context and the pipelines.
#pragma once

#include "gpu_resources.hpp"
#include "hatch/bake/gpu_baker.hpp"

namespace hatch::bake {

struct GpuBaker::Shared {
    detail::GpuContext ctx;
    detail::GpuPipelines pipelines;
};

} // namespace hatch::bake
