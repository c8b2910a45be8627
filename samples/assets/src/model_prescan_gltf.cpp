// prescanGltfJson / prescanGlb: the node graph of a glTF file (depth, instances, cycles,
// indices in range) and accessor counts against the buffers' sizes.
#include "model_prescan.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <vector>

namespace hatch::assets {

namespace {

using Json = nlohmann::json;

/// Strings longer than this (base64 buffers and images) are dropped while parsing.
constexpr size_t kMaxKeptString = 256;

Result<std::vector<std::vector<size_t>>> childrenOf(const Json& nodes) {
    std::vector<std::vector<size_t>> children(nodes.size());
    for (size_t n = 0; n < nodes.size(); ++n) {
        const Json& node = nodes[n];
        if (!node.is_object() || !node.contains("children"))
            continue;
        const Json& list = node["children"];
        if (!list.is_array())
            return makeError("node " + std::to_string(n) + ": children is not an array");
        for (const Json& child : list) {
            if (!child.is_number_unsigned() || child.get<uint64_t>() >= nodes.size())
                return makeError("node " + std::to_string(n) + " has a child out of range");
            children[n].push_back(child.get<size_t>());
        }
    }
    return children;
}

/// Root references: the nodes of every scene, or without scenes every node without a parent.
Result<std::vector<size_t>> rootsOf(const Json& gltf,
                                    const std::vector<std::vector<size_t>>& children) {
    std::vector<size_t> roots;
    if (gltf.contains("scenes") && gltf["scenes"].is_array()) {
        for (const Json& scene : gltf["scenes"]) {
            if (!scene.is_object() || !scene.contains("nodes") || !scene["nodes"].is_array())
                continue;
            for (const Json& node : scene["nodes"]) {
                if (!node.is_number_unsigned() || node.get<uint64_t>() >= children.size())
                    return makeError("a scene names a node out of range");
                roots.push_back(node.get<size_t>());
            }
        }
        return roots;
    }
    std::vector<bool> hasParent(children.size(), false);
    for (const auto& list : children)
        for (size_t c : list)
            hasParent[c] = true;
    for (size_t n = 0; n < children.size(); ++n)
        if (!hasParent[n])
            roots.push_back(n);
    return roots;
}

Result<void> checkNodeGraph(const Json& gltf, const PrescanLimits& limits) {
    if (!gltf.contains("nodes"))
        return {};
    const Json& nodes = gltf["nodes"];
    if (!nodes.is_array())
        return makeError("nodes is not an array");
    auto children = childrenOf(nodes);
    if (!children)
        return children.error();
    auto roots = rootsOf(gltf, *children);
    if (!roots)
        return roots.error();

    // Kahn's order over the whole graph: a cycle leaves nodes unordered.
    const size_t count = children->size();
    std::vector<size_t> parents(count, 0);
    for (const auto& list : *children)
        for (size_t c : list)
            ++parents[c];
    std::vector<size_t> order;
    for (size_t n = 0; n < count; ++n)
        if (parents[n] == 0)
            order.push_back(n);
    for (size_t i = 0; i < order.size(); ++i)
        for (size_t c : (*children)[order[i]])
            if (--parents[c] == 0)
                order.push_back(c);
    if (order.size() != count)
        return makeError("the node graph has a cycle");

    // Instances (paths from a root, saturating) and depth, in topological order.
    const uint64_t cap = limits.maxNodeInstances + 1;
    std::vector<uint64_t> instances(count, 0);
    std::vector<uint32_t> depth(count, 0);
    for (size_t r : *roots) {
        instances[r] = std::min(cap, instances[r] + 1);
        depth[r] = std::max<uint32_t>(depth[r], 1);
    }
    uint64_t total = 0;
    for (size_t n : order) {
        if (instances[n] == 0)
            continue;
        total = std::min(cap, total + instances[n]);
        if (total > limits.maxNodeInstances)
            return makeError("the node graph makes more than " +
                             std::to_string(limits.maxNodeInstances) + " node instances");
        if (depth[n] > limits.maxDepth)
            return makeError("the node tree is deeper than " + std::to_string(limits.maxDepth));
        for (size_t c : (*children)[n]) {
            instances[c] = std::min(cap, instances[c] + instances[n]);
            depth[c] = std::max(depth[c], depth[n] + 1);
        }
    }
    return {};
}

/// Every accessor's count at most the bytes of all buffers (an element takes one at least).
Result<void> checkAccessors(const Json& gltf, uint64_t fileBytes) {
    if (!gltf.contains("accessors") || !gltf["accessors"].is_array())
        return {};
    uint64_t bufferBytes = 0;
    if (gltf.contains("buffers") && gltf["buffers"].is_array())
        for (const Json& buffer : gltf["buffers"])
            if (buffer.is_object() && buffer.contains("byteLength") &&
                buffer["byteLength"].is_number_unsigned())
                bufferBytes += std::min<uint64_t>(buffer["byteLength"].get<uint64_t>(), 1ull << 40);
    // External buffers are bounded by the model file limit; embedded ones by the file.
    const uint64_t bound = std::max(bufferBytes, fileBytes);
    for (const Json& accessor : gltf["accessors"])
        if (accessor.is_object() && accessor.contains("count") &&
            accessor["count"].is_number_unsigned() && accessor["count"].get<uint64_t>() > bound)
            return makeError("an accessor count of " +
                             std::to_string(accessor["count"].get<uint64_t>()) +
                             " is out of range (more than the buffers hold)");
    return {};
}

} // namespace

Result<void> prescanGltfJson(std::string_view json, const PrescanLimits& limits) {
    const Json::parser_callback_t dropLongStrings = [](int, Json::parse_event_t event,
                                                       Json& value) {
        return !(event == Json::parse_event_t::value && value.is_string() &&
                 value.get_ref<const std::string&>().size() > kMaxKeptString);
    };
    const Json gltf = Json::parse(json.begin(), json.end(), dropLongStrings, false);
    if (gltf.is_discarded() || !gltf.is_object())
        return makeError("not valid glTF: the JSON does not parse to an object");
    if (auto graph = checkNodeGraph(gltf, limits); !graph)
        return graph;
    return checkAccessors(gltf, json.size());
}

Result<void> prescanGlb(std::span<const uint8_t> bytes, const PrescanLimits& limits) {
    const auto u32 = [&](size_t at) {
        uint32_t v = 0;
        std::memcpy(&v, bytes.data() + at, 4); // little-endian hosts only, as glTF itself
        return v;
    };
    if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0)
        return makeError("not a binary glTF file (no glTF header)");
    const uint32_t jsonLength = u32(12);
    if (u32(16) != 0x4E4F534Au || jsonLength > bytes.size() - 20)
        return makeError("binary glTF: the JSON chunk is missing or truncated");
    const std::string_view json(reinterpret_cast<const char*>(bytes.data() + 20), jsonLength);
    if (auto scanned = prescanGltfJson(json, limits); !scanned)
        return scanned;
    return {};
}

} // namespace hatch::assets
