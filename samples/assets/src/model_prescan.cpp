// prescanFormat and prescanModel: the dispatch by format.
#include "model_prescan.hpp"

#include <algorithm>

namespace hatch::assets {

namespace {

/// For other extensions: assimp also picks an importer by content, so the pre-scan does too.
PrescanFormat sniffed(std::span<const uint8_t> bytes) {
    std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t' || text.front() == '\n' ||
                             text.front() == '\r'))
        text.remove_prefix(1);
    if (text.starts_with("glTF"))
        return PrescanFormat::Glb;
    if (text.starts_with("{"))
        return PrescanFormat::Gltf;
    if (text.starts_with("<"))
        return PrescanFormat::Collada;
    if (text.starts_with("xof "))
        return PrescanFormat::DirectX;
    if (text.starts_with("ply"))
        return PrescanFormat::Ply;
    return PrescanFormat::Unknown;
}

} // namespace

PrescanFormat prescanFormat(const std::filesystem::path& path, std::span<const uint8_t> bytes) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; });
    if (extension == ".gltf")
        return PrescanFormat::Gltf;
    if (extension == ".glb")
        return PrescanFormat::Glb;
    if (extension == ".dae" || extension == ".xml" || extension == ".zae")
        return PrescanFormat::Collada;
    if (extension == ".x")
        return PrescanFormat::DirectX;
    if (extension == ".obj")
        return PrescanFormat::Obj;
    if (extension == ".ply")
        return PrescanFormat::Ply;
    if (extension == ".stl")
        return PrescanFormat::Stl;
    return sniffed(bytes);
}

Result<void> prescanModel(PrescanFormat format, std::span<const uint8_t> bytes,
                          const PrescanLimits& limits) {
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    switch (format) {
    case PrescanFormat::Gltf:
        return prescanGltfJson(text, limits);
    case PrescanFormat::Glb:
        return prescanGlb(bytes, limits);
    case PrescanFormat::Collada:
        return prescanXml(text, limits);
    case PrescanFormat::DirectX:
        return prescanDirectX(text, limits);
    case PrescanFormat::Obj:
        return prescanObj(text, limits);
    case PrescanFormat::Ply:
        return prescanPly(text);
    case PrescanFormat::Stl:
        return prescanStl(bytes);
    case PrescanFormat::Unknown:
        break;
    }
    return {};
}

} // namespace hatch::assets
