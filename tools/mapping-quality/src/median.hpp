// Order statistics of a sample.
#pragma once

#include <vector>

namespace hatch::mapping_quality {

/// The q-quantile (0 … 1) of `values` by linear interpolation between order statistics; 0 for
/// an empty sample. Takes a copy: the caller's order is kept.
double quantile(std::vector<double> values, double q);

inline double median(const std::vector<double>& values) {
    return quantile(values, 0.5);
}

} // namespace hatch::mapping_quality
