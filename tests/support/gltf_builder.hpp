// Small glTF 2.0 files written by tests: one buffer (a base64 data URI), accessors over it,
// and the JSON of nodes, meshes, materials, skins and animations given as text.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hatch::test {

class GltfBuilder {
public:
    /// Appends the floats as one accessor of `type` ("SCALAR", "VEC2", "VEC3", "VEC4",
    /// "MAT4"); returns its index. VEC3 accessors get min and max (glTF requires them for
    /// POSITION).
    uint32_t floats(const std::vector<float>& values, const std::string& type);
    /// Unsigned shorts (indices) as one SCALAR accessor.
    uint32_t indices(const std::vector<uint16_t>& values);
    /// Unsigned bytes as one VEC4 accessor (JOINTS_0).
    uint32_t joints(const std::vector<uint8_t>& values);

    /// The whole file: `body` is the JSON members after "asset" and before the buffers
    /// ("scene", "scenes", "nodes", "meshes", ...), without surrounding braces, ending
    /// without a comma.
    std::string json(const std::string& body) const;

private:
    uint32_t add(const void* data, size_t bytes, size_t count, uint32_t componentType,
                 const std::string& type, const std::string& extra);

    std::vector<uint8_t> buffer_;
    std::vector<std::string> views_, accessors_;
};

/// A quad in the XY plane facing +Z, x and y in [-1, 1], with UVs, as glTF mesh JSON parts:
/// adds its accessors to `gltf` and returns the "attributes" and "indices" members of one
/// primitive (without braces), to which a test adds "material".
std::string quadPrimitive(GltfBuilder& gltf, float z = 0.0f);

} // namespace hatch::test
