// A mesh in device-local buffers: vertices (binding 0), indices and, for a skinned mesh, its
// VertexSkin stream (binding 1), filled through staging buffers in one submission.
#pragma once

#include "hatch/mesh.hpp"
#include "hatch/vk/buffer.hpp"
#include "hatch/vk/dispatch.hpp"
#include "resources/submit_once.hpp"

namespace hatch::detail {

struct GpuMesh {
    vk::Buffer vertices;
    vk::Buffer indices;
    uint32_t indexCount = 0;
    bool hasUvs = true;
    /// TextureMapping::Auto maps by the UVs (measureUvQuality's fitForAuto), else triplanar.
    bool uvsFitAuto = true;
    vk::Buffer skin;         ///< VertexSkin per vertex (binding 1) when skinned
    uint32_t jointCount = 0; ///< 0: rigid
    vk::Buffer patchCoords;  ///< VertexPatchCoords per vertex (binding 2) when the mesh has them
    vk::Buffer colors;       ///< VertexColor per vertex (binding 3) when the mesh has them
    /// The largest side of the vertices' bounding box (TilingUnit::ObjectSize), > 0.
    float boundingSize = 1;
};

/// Uploads a validated `mesh` (validateMesh) with `submit`, which records and waits; the
/// buffers are ready for vertex input when it returns.
Result<GpuMesh> uploadGpuMesh(const vk::MemoryContext& memory, const vk::Dispatch& fn,
                              const MeshData& mesh, const SubmitOnce& submit);

} // namespace hatch::detail
