// Bounds.
#include "hatch/assets/model.hpp"

#include <algorithm>

namespace hatch::assets {

std::array<float, 3> Bounds::center() const {
    return {(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2};
}

float Bounds::largestSide() const {
    return std::max({max[0] - min[0], max[1] - min[1], max[2] - min[2]});
}

} // namespace hatch::assets
