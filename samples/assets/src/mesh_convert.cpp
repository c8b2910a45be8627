// convertMesh: vertices, triangles, then the normals and tangents the renderer needs.
#include "mesh_convert.hpp"

#include <cmath>

namespace hatch::assets {

namespace {

/// Normalises `n` in place; false when it has no usable direction.
bool normalise(aiVector3D& n) {
    const float length = n.Length();
    if (!std::isfinite(length) || length < 1e-12f)
        return false;
    n /= length;
    return true;
}

std::vector<uint32_t> triangles(const aiMesh& mesh, bool reverse) {
    std::vector<uint32_t> indices;
    indices.reserve(size_t(mesh.mNumFaces) * 3);
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3 || !face.mIndices)
            continue;
        indices.push_back(face.mIndices[0]);
        indices.push_back(face.mIndices[reverse ? 2 : 1]);
        indices.push_back(face.mIndices[reverse ? 1 : 2]);
    }
    return indices;
}

} // namespace

MeshData convertMesh(const aiMesh& mesh, const aiMatrix4x4& world) {
    aiMatrix3x3 normalMatrix(world);
    const bool mirrored = normalMatrix.Determinant() < 0;
    normalMatrix.Inverse().Transpose();

    MeshData out;
    out.hasUvs = mesh.HasTextureCoords(0);
    bool normalsUsable = mesh.HasNormals();
    out.vertices.resize(mesh.mNumVertices);
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
        Vertex& v = out.vertices[i];
        const aiVector3D p = world * mesh.mVertices[i];
        v.position[0] = p.x;
        v.position[1] = p.y;
        v.position[2] = p.z;
        aiVector3D n(0, 1, 0);
        if (normalsUsable) {
            n = normalMatrix * mesh.mNormals[i];
            normalsUsable = normalise(n);
        }
        v.normal[0] = n.x;
        v.normal[1] = n.y;
        v.normal[2] = n.z;
        v.uv[0] = out.hasUvs ? mesh.mTextureCoords[0][i].x : 0.0f;
        v.uv[1] = out.hasUvs ? mesh.mTextureCoords[0][i].y : 0.0f;
        v.tangent[0] = 1;
        v.tangent[1] = v.tangent[2] = 0;
        v.tangent[3] = 1;
    }
    out.indices = triangles(mesh, mirrored);
    if (!normalsUsable)
        computeNormals(out);
    computeTangents(out);
    return out;
}

} // namespace hatch::assets
