// convertMesh: one assimp mesh, placed by its node's world transform, as a hatch::MeshData.
#pragma once

#include "hatch/mesh.hpp"

#include <assimp/mesh.h>

namespace hatch::assets {

/// Positions are transformed by `world`, normals by its inverse transpose (then normalised);
/// a mirroring transform (negative determinant) reverses the winding so that front faces
/// stay counter-clockwise. Only triangles are kept (points and lines are dropped), so the
/// result may have no indices. Normals are computed (hatch::computeNormals) when the mesh
/// has none or any is unusable; tangents are always computed from the UVs; hasUvs is false
/// without a first UV channel.
MeshData convertMesh(const aiMesh& mesh, const aiMatrix4x4& world);

} // namespace hatch::assets
