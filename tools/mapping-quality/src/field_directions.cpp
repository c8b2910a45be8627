// fieldDirections through hatch::form.
#include "hatch/mapping_quality/field_directions.hpp"

#include "hatch/form/direction_field.hpp"

namespace hatch::mapping_quality {

Result<std::vector<std::array<float, 3>>> fieldDirections(const MeshData& mesh) {
    auto field = form::computeDirectionField(mesh);
    if (!field)
        return field.error();
    return std::move(field->directions);
}

} // namespace hatch::mapping_quality
