// measureRendering.
#include "hatch/mapping_quality/measure_rendering.hpp"

#include <optional>

namespace hatch::mapping_quality {

Result<Measured> measureRendering(ToneRenderer& renderer, std::span<const SceneMesh> meshes,
                                  std::span<const std::vector<std::array<float, 3>>> fields,
                                  const ToneRequest& request, const CellOptions& cells,
                                  std::span<const std::vector<std::array<float, 3>>> curvature) {
    auto rgba = renderer.render(request);
    if (!rgba)
        return rgba.error();
    std::vector<FieldMesh> placed;
    for (size_t i = 0; i < meshes.size(); ++i) {
        FieldMesh mesh;
        mesh.mesh = &meshes[i].mesh;
        mesh.model = meshes[i].model;
        mesh.doubleSided = request.doubleSided;
        if (i < fields.size())
            mesh.directions = fields[i];
        placed.push_back(mesh);
    }
    const ScreenField field = rasteriseField(placed, request.camera, request.width, request.height);
    std::optional<ScreenField> raw;
    if (!curvature.empty()) {
        for (size_t i = 0; i < placed.size(); ++i)
            placed[i].directions = i < curvature.size()
                                       ? std::span<const std::array<float, 3>>(curvature[i])
                                       : std::span<const std::array<float, 3>>();
        raw = rasteriseField(placed, request.camera, request.width, request.height);
    }
    Measured measured;
    measured.quality = measureImage(darknessFromRgba(*rgba, request.width, request.height), field,
                                    cells, raw ? &*raw : nullptr);
    measured.rgba = std::move(*rgba);
    return measured;
}

} // namespace hatch::mapping_quality
