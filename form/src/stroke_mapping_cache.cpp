#include "hatch/form/stroke_mapping_cache.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace hatch::form {

namespace {

/// Bumped whenever the algorithm's output changes, so old caches are recomputed. 2: single-slot
/// triangles; 3: field-aligned (half way), phase-matched patches; 4: both.
constexpr uint32_t kAlgorithmVersion = 4;
constexpr char kMagic[4] = {'H', 'F', 'S', 'M'};
constexpr size_t kHeaderBytes = 4 + 4 + 8 + 4 + 4 + 4;

struct Fnv {
    uint64_t h = 1469598103934665603ull;
    void add(const void* data, size_t size) {
        const auto* p = static_cast<const uint8_t*>(data);
        for (size_t i = 0; i < size; ++i)
            h = (h ^ p[i]) * 1099511628211ull;
    }
    template <class T> void add(const T& value) { add(&value, sizeof value); }
};

/// Writes values one after another into a buffer sized beforehand.
struct Writer {
    std::vector<uint8_t>& out;
    size_t at = 0;
    template <class T> void put(const T& value) {
        std::memcpy(out.data() + at, &value, sizeof value);
        at += sizeof value;
    }
};

template <class T> T get(std::span<const uint8_t> bytes, size_t& at) {
    T value;
    std::memcpy(&value, bytes.data() + at, sizeof value);
    at += sizeof value;
    return value;
}

Error bad(const std::string& why) {
    return makeError("stroke mapping cache: " + why);
}

} // namespace

uint64_t strokeMappingKey(const MeshData& mesh, const StrokeMappingOptions& o) {
    Fnv f;
    f.add(kStrokeMappingFormatVersion);
    f.add(kAlgorithmVersion);
    for (const Vertex& v : mesh.vertices) {
        f.add(v.position);
        f.add(v.normal);
    }
    f.add(mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
    f.add(o.field.smoothness);
    f.add(o.field.fallbackAxis);
    f.add(o.patchSpacing);
    f.add(o.maxNormalAngleDegrees);
    f.add(o.seed);
    f.add(o.singleSlotShare);
    f.add(o.fieldAlignedPatches);
    f.add(o.phaseMatchedPatches);
    return f.h;
}

std::vector<uint8_t> encodeStrokeMapping(const StrokeMapping& mapping, uint64_t key) {
    const MeshData& m = mapping.mesh;
    std::vector<uint8_t> out(kHeaderBytes + m.vertices.size() * (4 + sizeof(VertexPatchCoords)) +
                             m.indices.size() * 4 + 8);
    Writer w{out};
    uint32_t magic;
    std::memcpy(&magic, kMagic, 4);
    w.put(magic);
    w.put(kStrokeMappingFormatVersion);
    w.put(key);
    uint32_t inputVertices = 0;
    for (uint32_t s : mapping.sourceVertex)
        inputVertices = std::max(inputVertices, s + 1);
    w.put(inputVertices);
    w.put(uint32_t(m.vertices.size()));
    w.put(uint32_t(m.indices.size()));
    for (size_t v = 0; v < m.vertices.size(); ++v) {
        w.put(mapping.sourceVertex[v]);
        w.put(m.patchCoords[v]);
    }
    for (uint32_t i : m.indices)
        w.put(i);
    Fnv f;
    f.add(out.data(), w.at);
    w.put(f.h);
    return out;
}

Result<StrokeMapping> decodeStrokeMapping(std::span<const uint8_t> bytes, uint64_t key,
                                          const MeshData& input) {
    if (bytes.size() < kHeaderBytes + 8 || std::memcmp(bytes.data(), kMagic, 4) != 0)
        return bad("not a stroke mapping file");
    Fnv f;
    f.add(bytes.data(), bytes.size() - 8);
    size_t at = bytes.size() - 8;
    if (get<uint64_t>(bytes, at) != f.h)
        return bad("checksum mismatch (damaged file)");
    at = 4;
    if (get<uint32_t>(bytes, at) != kStrokeMappingFormatVersion)
        return bad("another format version");
    if (get<uint64_t>(bytes, at) != key)
        return bad("computed for another mesh or other options (stale)");
    const uint32_t inputVertices = get<uint32_t>(bytes, at);
    const uint64_t vertices = get<uint32_t>(bytes, at), indices = get<uint32_t>(bytes, at);
    if (inputVertices > input.vertices.size())
        return bad("made for a mesh with more vertices");
    if (bytes.size() != kHeaderBytes + vertices * (4 + sizeof(VertexPatchCoords)) + indices * 4 + 8)
        return bad("size does not match its counts");
    StrokeMapping out;
    MeshData& m = out.mesh;
    m.hasUvs = input.hasUvs;
    m.jointCount = input.jointCount;
    m.vertices.reserve(vertices);
    m.patchCoords.reserve(vertices);
    for (uint64_t v = 0; v < vertices; ++v) {
        const uint32_t source = get<uint32_t>(bytes, at);
        if (source >= input.vertices.size())
            return bad("a source vertex out of range");
        out.sourceVertex.push_back(source);
        m.vertices.push_back(input.vertices[source]);
        m.patchCoords.push_back(get<VertexPatchCoords>(bytes, at));
        if (!input.skin.empty())
            m.skin.push_back(input.skin[source]);
        if (!input.colors.empty())
            m.colors.push_back(input.colors[source]);
    }
    m.indices.reserve(indices);
    for (uint64_t i = 0; i < indices; ++i)
        m.indices.push_back(get<uint32_t>(bytes, at));
    if (std::string problem = validateMesh(m); !problem.empty())
        return bad(problem);
    return out;
}

} // namespace hatch::form
