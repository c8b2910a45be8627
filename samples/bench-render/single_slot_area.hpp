// The benchmark's report on a field mapping: how much of the surface draws with one patch slot
// (one TAM lookup per fragment instead of two).
#pragma once

#include "hatch/mesh.hpp"

namespace hatch::bench {

/// The share of `mesh`'s surface area (0 to 1) on triangles whose second patch slot has weight
/// exactly 0 at every corner (hatch::form's single-slot triangles). 0 for a mesh without
/// patch coordinates or area.
double singleSlotAreaFraction(const MeshData& mesh);

} // namespace hatch::bench
