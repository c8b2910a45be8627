// Small model files for the import tests, written as text (glTF with data-URI buffers).
#pragma once

#include <cstdint>
#include <string>

namespace hatch::test {

/// A strip from x = 0 to 2, y in [-0.25, 0.25], skinned to the joint "Corpse" (x < 1) and its
/// child "Head" (x > 1), under "Armature". The mesh's node is called "Corpse" too and comes
/// first in the file, turned 90 degrees about X (a transform that must not move a skinned
/// mesh). Clip "rise" lifts the bone "Corpse" from y = 0 to y = `rise` over 1 s.
std::string corpseGltf(float rise = 1.0f);

/// Three quads facing +Z: "leaf" (double-sided, alpha MASK at 0.3) at z = 0, "glass" (alpha
/// BLEND) at z = 1 and "painted" (opaque, COLOR_0 half red and half blue, base colour factor
/// 0.5) at z = 2.
std::string materialsGltf();

/// One double-sided quad facing +Z (x, y in [-1, 1]), named "cape"; `uScale` stretches its
/// UVs along u.
std::string capeGltf(float uScale = 1.0f);

/// One quad facing +Z (x, y in [-1, 1]) named "leaf", its base-colour texture `image` (a
/// file next to the model) and alphaMode `alphaMode` ("OPAQUE", "MASK", "BLEND") at cutoff 0.5.
std::string texturedLeafGltf(const std::string& image, const std::string& alphaMode);

/// A double-sided cape: half a cylinder of radius 1 about +Y (y in [-1, 1]), open towards -Z,
/// normals pointing out of the cylinder (its inside is its back), `segments` around.
std::string curvedCapeGltf(uint32_t segments = 16);

} // namespace hatch::test
