// measureRendering.
#include "hatch/mapping_quality/measure_rendering.hpp"

namespace hatch::mapping_quality {

Result<Measured> measureRendering(ToneRenderer& renderer, std::span<const SceneMesh> meshes,
                                  std::span<const std::vector<std::array<float, 3>>> fields,
                                  const ToneRequest& request, const CellOptions& cells) {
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
    Measured measured;
    measured.quality =
        measureImage(darknessFromRgba(*rgba, request.width, request.height), field, cells);
    measured.rgba = std::move(*rgba);
    return measured;
}

} // namespace hatch::mapping_quality
