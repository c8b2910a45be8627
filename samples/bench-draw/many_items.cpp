#include "many_items.hpp"

#include "hatch/offscreen.hpp"

#include <cmath>
#include <cstring>

namespace hatch::bench {

namespace {

/// Columns and rows of a 16:9 grid of at least `count` cells.
std::pair<uint32_t, uint32_t> gridShape(uint32_t count) {
    const auto columns = uint32_t(std::ceil(std::sqrt(double(count) * 16.0 / 9.0)));
    return {columns, (count + columns - 1) / columns};
}

} // namespace

std::vector<DrawItem> manyItems(uint32_t count, std::span<const MeshId> meshes,
                                uint32_t materialCount) {
    const auto [columns, rows] = gridShape(count);
    std::vector<DrawItem> items(count);
    for (uint32_t i = 0; i < count; ++i) {
        DrawItem& item = items[i];
        item.mesh = meshes[i % meshes.size()];
        item.material = i % materialCount;
        const float scale = 0.45f;
        item.model[0] = item.model[5] = item.model[10] = scale;
        item.model[12] = float(i % columns) - 0.5f * float(columns - 1);
        item.model[13] = 0.5f * float(rows - 1) - float(i / columns);
        const float hue = float(i % 7) / 7.0f;
        item.objectColor[0] = 0.6f + 0.4f * std::cos(6.2832f * hue);
        item.objectColor[1] = 0.6f + 0.4f * std::cos(6.2832f * (hue + 0.33f));
        item.objectColor[2] = 0.6f + 0.4f * std::cos(6.2832f * (hue + 0.67f));
    }
    return items;
}

std::vector<Material> manyMaterials(uint32_t count, std::span<const TamId> tams, bool varyTone) {
    std::vector<Material> materials(count);
    const ToneEvaluation tones[] = {ToneEvaluation::PerFragment, ToneEvaluation::Filtered,
                                    ToneEvaluation::PerVertex, ToneEvaluation::InterpolatedLookup};
    const LookupSource lookups[] = {LookupSource::Diffuse, LookupSource::DiffuseAndSpecular};
    for (uint32_t i = 0; i < count; ++i) {
        Material& m = materials[i];
        m.tam = tams[i % tams.size()];
        m.tone = varyTone ? tones[(i / uint32_t(tams.size())) % 4] : ToneEvaluation::Filtered;
        m.lookup = lookups[(i / 2) % 2];
        m.combine = i % 3 == 0 ? LightCombine::Sum : LightCombine::Max;
        m.showObjectColor = i % 2 == 1;
        m.tiling = 1.0f + float(i % 3);
        m.hatchForeground[2] = float(i % 4) * 0.1f;
    }
    return materials;
}

Camera manyItemsCamera(uint32_t count) {
    const auto [columns, rows] = gridShape(count);
    // Far enough back that the grid's width fills the 16:9 view (vertical field of view 0.8).
    const float halfWidth = 0.5f * float(columns), halfHeight = 0.5f * float(rows);
    const float distance = std::max(halfHeight, halfWidth * 9.0f / 16.0f) / std::tan(0.4f) + 1.0f;
    Camera camera;
    const Mat4 view = lookAt({0, 0, distance}, {0, 0, 0}, {0, 1, 0});
    const Mat4 projection = perspective(0.8f, 16.0f / 9.0f, 0.5f, distance + 5.0f);
    std::memcpy(camera.view, view.data(), sizeof camera.view);
    std::memcpy(camera.projection, projection.data(), sizeof camera.projection);
    camera.position[2] = distance;
    return camera;
}

} // namespace hatch::bench
