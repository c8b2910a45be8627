#include "test_models.hpp"

#include "gltf_builder.hpp"

#include <cmath>
#include <vector>

namespace hatch::test {

std::string corpseGltf(float rise) {
    GltfBuilder gltf;
    const uint32_t position =
        gltf.floats({0, -0.25f, 0, 2, -0.25f, 0, 2, 0.25f, 0, 0, 0.25f, 0}, "VEC3");
    const uint32_t index = gltf.indices({0, 1, 2, 0, 2, 3});
    const uint32_t joints = gltf.joints({0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0});
    const uint32_t weights = gltf.floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
    const uint32_t inverseBind = gltf.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0,  0, 0, 1,
                                              1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1},
                                             "MAT4");
    const uint32_t times = gltf.floats({0, 1}, "SCALAR");
    const uint32_t lifts = gltf.floats({0, 0, 0, 0, rise, 0}, "VEC3");
    return gltf.json(
        "\"scene\":0,\"scenes\":[{\"nodes\":[0,1]}],"
        "\"nodes\":[{\"name\":\"Corpse\",\"mesh\":0,\"skin\":0,"
        "\"rotation\":[0.70710678,0,0,0.70710678]},"
        "{\"name\":\"Armature\",\"children\":[2]},"
        "{\"name\":\"Corpse\",\"children\":[3]},"
        "{\"name\":\"Head\",\"translation\":[1,0,0]}],"
        "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" +
        std::to_string(position) + ",\"JOINTS_0\":" + std::to_string(joints) +
        ",\"WEIGHTS_0\":" + std::to_string(weights) + "},\"indices\":" + std::to_string(index) +
        "}]}],"
        "\"skins\":[{\"joints\":[2,3],\"inverseBindMatrices\":" +
        std::to_string(inverseBind) +
        "}],"
        "\"animations\":[{\"name\":\"rise\",\"samplers\":[{\"input\":" +
        std::to_string(times) + ",\"output\":" + std::to_string(lifts) +
        "}],\"channels\":[{\"sampler\":0,\"target\":{\"node\":2,\"path\":\"translation\"}}]}]");
}

std::string materialsGltf() {
    GltfBuilder gltf;
    const std::string masked = quadPrimitive(gltf, 0);
    const std::string blended = quadPrimitive(gltf, 1);
    const std::string coloured = quadPrimitive(gltf, 2);
    const uint32_t colors = gltf.floats({1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1}, "VEC4");
    return gltf.json(
        "\"scene\":0,\"scenes\":[{\"nodes\":[0,1,2]}],"
        "\"nodes\":[{\"name\":\"leaf\",\"mesh\":0},{\"name\":\"glass\",\"mesh\":1},"
        "{\"name\":\"painted\",\"mesh\":2}],"
        "\"materials\":[{\"doubleSided\":true,\"alphaMode\":\"MASK\",\"alphaCutoff\":0.3},"
        "{\"alphaMode\":\"BLEND\"},"
        "{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,0.5,0.5,1]}}],"
        "\"meshes\":[{\"primitives\":[{" +
        masked + ",\"material\":0}]},{\"primitives\":[{" + blended +
        ",\"material\":1}]},{\"primitives\":[{" + coloured.substr(0, coloured.find('}')) +
        ",\"COLOR_0\":" + std::to_string(colors) + coloured.substr(coloured.find('}')) +
        ",\"material\":2}]}]");
}

std::string capeGltf(float uScale) {
    GltfBuilder gltf;
    const uint32_t position = gltf.floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3");
    const uint32_t normal = gltf.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    const uint32_t uv = gltf.floats({0, 1, uScale, 1, uScale, 0, 0, 0}, "VEC2");
    const uint32_t index = gltf.indices({0, 1, 2, 0, 2, 3});
    return gltf.json("\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
                     "\"nodes\":[{\"name\":\"cape\",\"mesh\":0}],"
                     "\"materials\":[{\"doubleSided\":true}],"
                     "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" +
                     std::to_string(position) + ",\"NORMAL\":" + std::to_string(normal) +
                     ",\"TEXCOORD_0\":" + std::to_string(uv) +
                     "},\"indices\":" + std::to_string(index) + ",\"material\":0}]}]");
}

std::string texturedLeafGltf(const std::string& image, const std::string& alphaMode) {
    GltfBuilder gltf;
    const std::string quad = quadPrimitive(gltf, 0);
    return gltf.json("\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
                     "\"nodes\":[{\"name\":\"leaf\",\"mesh\":0}],"
                     "\"images\":[{\"uri\":\"" +
                     image +
                     "\"}],\"textures\":[{\"source\":0}],"
                     "\"materials\":[{\"alphaMode\":\"" +
                     alphaMode +
                     "\",\"alphaCutoff\":0.5,\"pbrMetallicRoughness\":{\"baseColorTexture\":"
                     "{\"index\":0}}}],"
                     "\"meshes\":[{\"primitives\":[{" +
                     quad + ",\"material\":0}]}]");
}

std::string curvedCapeGltf(uint32_t segments) {
    GltfBuilder gltf;
    std::vector<float> positions, normals, uvs;
    std::vector<uint16_t> indices;
    constexpr float kPi = 3.14159265f;
    for (uint32_t i = 0; i <= segments; ++i) {
        const float a = kPi * float(i) / float(segments); // from +X over +Z to -X
        const float x = std::cos(a), z = std::sin(a);
        for (float y : {-1.0f, 1.0f}) {
            positions.insert(positions.end(), {x, y, z});
            normals.insert(normals.end(), {x, 0, z});
            uvs.insert(uvs.end(), {float(i) / float(segments) * kPi, (1 - y) / 2});
        }
    }
    for (uint32_t i = 0; i < segments; ++i) {
        const auto b = uint16_t(2 * i);
        // Counter-clockwise seen from outside (+radial).
        indices.insert(indices.end(), {b, uint16_t(b + 1), uint16_t(b + 2), uint16_t(b + 1),
                                       uint16_t(b + 3), uint16_t(b + 2)});
    }
    const uint32_t position = gltf.floats(positions, "VEC3");
    const uint32_t normal = gltf.floats(normals, "VEC3");
    const uint32_t uv = gltf.floats(uvs, "VEC2");
    const uint32_t index = gltf.indices(indices);
    return gltf.json("\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
                     "\"nodes\":[{\"name\":\"cape\",\"mesh\":0}],"
                     "\"materials\":[{\"doubleSided\":true}],"
                     "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" +
                     std::to_string(position) + ",\"NORMAL\":" + std::to_string(normal) +
                     ",\"TEXCOORD_0\":" + std::to_string(uv) +
                     "},\"indices\":" + std::to_string(index) + ",\"material\":0}]}]");
}

} // namespace hatch::test
