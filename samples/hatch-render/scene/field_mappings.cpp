#include "field_mappings.hpp"

#include "object_materials.hpp"
#include "tam_cache.hpp"

#include "hatch/bake/atomic_file.hpp"
#include "hatch/form/stroke_mapping_cache.hpp"
#include "hatch/samples/message_text.hpp"

#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace hatch::render_cli {

namespace {

/// Where a mapping with `key` is cached: in a folder next to the model (MODEL.hatch-field/, one
/// file per mesh), then in the cache folder.
std::vector<fs::path> cacheCandidates(const SceneObject& object, uint64_t key) {
    char name[40];
    std::snprintf(name, sizeof name, "%016" PRIx64 ".hfield", key);
    std::vector<fs::path> out;
    if (object.mesh == MeshKind::Model && !object.modelPath.empty())
        out.push_back(fs::path(object.modelPath + ".hatch-field") / name);
    if (auto folder = cacheFolder())
        out.push_back(*folder / "field" / name);
    return out;
}

std::optional<form::StrokeMapping> loadCached(const std::vector<fs::path>& candidates, uint64_t key,
                                              const MeshData& mesh, std::string& from) {
    for (const fs::path& file : candidates) {
        std::error_code ec;
        if (!fs::is_regular_file(file, ec))
            continue;
        auto bytes = bake::readFile(file.string(), uint64_t(1) << 31);
        if (!bytes)
            continue;
        auto decoded = form::decodeStrokeMapping(*bytes, key, mesh);
        if (decoded) {
            from = file.string();
            return std::move(*decoded);
        }
        std::fprintf(stderr, "hatch-render: warning: %s: %s; recomputing\n",
                     samples::escapedText(file.string()).c_str(),
                     samples::escapedText(decoded.error().message).c_str());
    }
    return std::nullopt;
}

/// Writes the mapping to the first candidate that accepts it; "" when none does.
std::string storeCached(const std::vector<fs::path>& candidates,
                        const std::vector<uint8_t>& bytes) {
    std::string reasons;
    for (const fs::path& file : candidates) {
        std::error_code ec;
        fs::create_directories(file.parent_path(), ec);
        auto written = bake::writeFileAtomically(file.string(), bytes);
        if (written)
            return file.string();
        reasons += (reasons.empty() ? "" : "; ") + written.error().message;
    }
    if (!candidates.empty())
        std::fprintf(stderr, "hatch-render: warning: field mapping cache not written: %s\n",
                     samples::escapedText(reasons).c_str());
    return {};
}

} // namespace

std::optional<RenderFailure> applyFieldMappings(const RenderOptions& options,
                                                SceneContent& content) {
    auto materials = objectMaterials(options, 0, std::vector<TamId>(options.tams.size(), 0));
    if (auto* failure = std::get_if<RenderFailure>(&materials))
        return *failure;
    const auto& byObject = std::get<std::vector<Material>>(materials);
    const form::StrokeMappingOptions mappingOptions;
    for (size_t i = 0; i < content.draws.size(); ++i) {
        SceneDraw& draw = content.draws[i];
        if (draw.object >= byObject.size() || options.objects.size() <= draw.object ||
            byObject[draw.object].mapping != TextureMapping::Field ||
            !byObject[draw.object].hatching)
            continue;
        const SceneObject& object = options.objects[draw.object];
        const uint64_t key = form::strokeMappingKey(draw.mesh, mappingOptions);
        const auto candidates = cacheCandidates(object, key);
        const std::string what = samples::escapedText(object.origin) + " mesh " + std::to_string(i);
        std::string from;
        if (auto cached = loadCached(candidates, key, draw.mesh, from)) {
            std::printf("field mapping of %s: read %s\n", what.c_str(),
                        samples::escapedText(from).c_str());
            draw.mesh = std::move(cached->mesh);
            continue;
        }
        const auto start = std::chrono::steady_clock::now();
        auto mapping = form::buildStrokeMapping(draw.mesh, mappingOptions);
        if (!mapping)
            return samples::runtimeError(what + ": field mapping: " + mapping.error().message);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::string stored =
            storeCached(candidates, form::encodeStrokeMapping(*mapping, key));
        std::printf("field mapping of %s: %zu triangles, %u patches, computed in %.2f s%s%s\n",
                    what.c_str(), draw.mesh.indices.size() / 3, mapping->patchCount, seconds,
                    stored.empty() ? "" : ", cached in ", samples::escapedText(stored).c_str());
        draw.mesh = std::move(mapping->mesh);
    }
    return std::nullopt;
}

} // namespace hatch::render_cli
