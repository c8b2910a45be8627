// fieldDirections and prepareField through hatch::form.
#include "hatch/mapping_quality/field_directions.hpp"

#include "hatch/form/direction_field.hpp"
#include "hatch/form/stroke_mapping.hpp"

#include <chrono>
#include <limits>

namespace hatch::mapping_quality {

Result<std::vector<std::array<float, 3>>> fieldDirections(const MeshData& mesh) {
    auto field = form::computeDirectionField(mesh);
    if (!field)
        return field.error();
    return std::move(field->directions);
}

Result<std::vector<std::array<float, 3>>> rawCurvatureDirections(const MeshData& mesh) {
    form::DirectionFieldOptions options;
    options.smoothness = kRawSmoothness;
    auto field = form::computeDirectionField(mesh, options);
    if (!field)
        return field.error();
    constexpr float kNone = std::numeric_limits<float>::quiet_NaN();
    for (size_t v = 0; v < field->directions.size(); ++v)
        if (!(field->anisotropy[v] >= kClearAnisotropy))
            field->directions[v] = {kNone, kNone, kNone};
    return std::move(field->directions);
}

Result<PreparedField> prepareField(std::vector<SceneMesh>& meshes, bool strokeMapping,
                                   const form::StrokeMappingOptions& mappingOptions) {
    PreparedField prepared;
    for (const SceneMesh& mesh : meshes) {
        auto raw = rawCurvatureDirections(mesh.mesh);
        if (!raw)
            return raw.error();
        prepared.curvature.push_back(std::move(*raw));
    }
    const auto start = std::chrono::steady_clock::now();
    for (size_t m = 0; m < meshes.size(); ++m) {
        SceneMesh& mesh = meshes[m];
        if (!strokeMapping) {
            auto field = fieldDirections(mesh.mesh);
            if (!field)
                return field.error();
            prepared.fields.push_back(std::move(*field));
            continue;
        }
        auto mapping = form::buildStrokeMapping(mesh.mesh, mappingOptions);
        if (!mapping)
            return mapping.error();
        std::vector<std::array<float, 3>> field, curvature;
        field.reserve(mapping->sourceVertex.size());
        curvature.reserve(mapping->sourceVertex.size());
        for (uint32_t source : mapping->sourceVertex) {
            field.push_back(mapping->field.directions.at(source));
            curvature.push_back(prepared.curvature[m].at(source));
        }
        prepared.curvature[m] = std::move(curvature);
        mesh.mesh = std::move(mapping->mesh);
        prepared.fields.push_back(std::move(field));
    }
    prepared.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return prepared;
}

} // namespace hatch::mapping_quality
