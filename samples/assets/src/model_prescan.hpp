// prescanModel: limits that must hold *inside* assimp, checked on the file's bytes before
// assimp sees them. assimp recurses once per level of a node tree (a glTF, Collada or .x
// file 20,000 levels deep overflows the stack), allocates what a file's counts claim (PLY
// element counts, Collada count attributes, .x array sizes: bad_alloc), multiplies shared
// glTF children into one node per path, and slows down quadratically with the number of OBJ
// objects and groups. The pre-scan is one linear pass over the file (for glTF, a parse of
// its JSON without the buffer data).
#pragma once

#include "hatch/result.hpp"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace hatch::assets {

struct PrescanLimits {
    uint32_t maxDepth = 1000;              ///< node tree levels; XML elements and .x braces nested
    uint64_t maxNodeInstances = 1'000'000; ///< glTF nodes counted once per path from a root
    uint64_t maxObjGroups = 10'000;        ///< OBJ "o", "g" and "usemtl" lines
};

/// What the pre-scan knows of a format.
enum class PrescanFormat { Gltf, Glb, Collada, DirectX, Obj, Ply, Stl, Unknown };

/// The format by extension (lower-cased), else by content (JSON, XML, "glTF", "xof ",
/// "ply"); Unknown for every other format assimp reads.
PrescanFormat prescanFormat(const std::filesystem::path& path, std::span<const uint8_t> bytes);

/// Checks `bytes`, the content of a file of format `format`. Unknown formats pass.
Result<void> prescanModel(PrescanFormat format, std::span<const uint8_t> bytes,
                          const PrescanLimits& limits = {});

// Per format (model_prescan_*.cpp).
Result<void> prescanGltfJson(std::string_view json, const PrescanLimits& limits);
Result<void> prescanGlb(std::span<const uint8_t> bytes, const PrescanLimits& limits);
Result<void> prescanXml(std::string_view text, const PrescanLimits& limits);
Result<void> prescanDirectX(std::string_view text, const PrescanLimits& limits);
Result<void> prescanObj(std::string_view text, const PrescanLimits& limits);
Result<void> prescanPly(std::string_view text);
Result<void> prescanStl(std::span<const uint8_t> bytes);

} // namespace hatch::assets
