// A stroke mapping as bytes, for caching it on disk next to a model: a small versioned binary
// format keyed by a hash of the input mesh and the options, so a stale or damaged file is
// recognised and recomputed instead of trusted. No file I/O here (the caller writes the
// bytes, atomically).
//
// Layout (little-endian): "HFSM", format version (u32), key (u64), input vertex count (u32),
// vertex count (u32), index count (u32), then per vertex its source vertex (u32) and its
// VertexPatchCoords (6 f32), then the indices (u32), then an FNV-1a 64 checksum of every
// byte before it.
#pragma once

#include "hatch/form/stroke_mapping.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace hatch::form {

inline constexpr uint32_t kStrokeMappingFormatVersion = 1;

/// A hash of what the mapping depends on: the mesh's positions, normals and indices, the
/// options, and the format and algorithm version.
uint64_t strokeMappingKey(const hatch::MeshData& mesh, const StrokeMappingOptions& options);

/// The bytes of `mapping`, computed for a mesh whose key is `key`.
std::vector<uint8_t> encodeStrokeMapping(const StrokeMapping& mapping, uint64_t key);

/// The mapped mesh from `bytes`, rebuilt on `input` (its vertex attributes and skin are
/// copied from there). Errors (InvalidArgument): a wrong magic, version, key or checksum, a
/// size that does not match, a source vertex or index out of range, or a result that fails
/// validateMesh. StrokeMapping::field is left empty.
hatch::Result<StrokeMapping> decodeStrokeMapping(std::span<const uint8_t> bytes, uint64_t key,
                                                 const hatch::MeshData& input);

} // namespace hatch::form
