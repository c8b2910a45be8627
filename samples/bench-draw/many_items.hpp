// The many-items scene of hatch-bench-draw: a grid of small meshes, each with one of N
// materials that spread over M TAMs and vary every option that changes the pipeline.
#pragma once

#include "hatch/renderer.hpp"

#include <vector>

namespace hatch::bench {

/// `count` items on a grid that fills a 16:9 view of the camera manyItemsCamera() gives, using
/// the meshes `meshes` in turn and material i % materialCount.
std::vector<DrawItem> manyItems(uint32_t count, std::span<const MeshId> meshes,
                                uint32_t materialCount);

/// `count` materials over the TAMs `tams`: lookup sources, combine, colours and tiling vary with
/// the index, and with `varyTone` the tone evaluation too (per fragment, filtered, per vertex,
/// interpolated lookup); else every material is filtered.
std::vector<Material> manyMaterials(uint32_t count, std::span<const TamId> tams, bool varyTone);

/// The camera that sees the whole grid at aspect 16:9.
Camera manyItemsCamera(uint32_t count);

} // namespace hatch::bench
