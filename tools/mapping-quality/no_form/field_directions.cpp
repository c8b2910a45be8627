// fieldDirections in a build without hatch::form: no field (the angle columns stay empty).
#include "hatch/mapping_quality/field_directions.hpp"

namespace hatch::mapping_quality {

Result<std::vector<std::array<float, 3>>> fieldDirections(const MeshData&) {
    return std::vector<std::array<float, 3>>{};
}

} // namespace hatch::mapping_quality
