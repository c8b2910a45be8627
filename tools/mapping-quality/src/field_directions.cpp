// fieldDirections and prepareField through hatch::form.
#include "hatch/mapping_quality/field_directions.hpp"

#include "hatch/form/direction_field.hpp"
#include "hatch/form/stroke_mapping.hpp"

#include <chrono>

namespace hatch::mapping_quality {

Result<std::vector<std::array<float, 3>>> fieldDirections(const MeshData& mesh) {
    auto field = form::computeDirectionField(mesh);
    if (!field)
        return field.error();
    return std::move(field->directions);
}

Result<PreparedField> prepareField(std::vector<SceneMesh>& meshes, bool strokeMapping) {
    const auto start = std::chrono::steady_clock::now();
    PreparedField prepared;
    for (SceneMesh& mesh : meshes) {
        if (!strokeMapping) {
            auto field = fieldDirections(mesh.mesh);
            if (!field)
                return field.error();
            prepared.fields.push_back(std::move(*field));
            continue;
        }
        auto mapping = form::buildStrokeMapping(mesh.mesh);
        if (!mapping)
            return mapping.error();
        std::vector<std::array<float, 3>> field;
        field.reserve(mapping->sourceVertex.size());
        for (uint32_t source : mapping->sourceVertex)
            field.push_back(mapping->field.directions.at(source));
        mesh.mesh = std::move(mapping->mesh);
        prepared.fields.push_back(std::move(field));
    }
    prepared.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return prepared;
}

} // namespace hatch::mapping_quality
