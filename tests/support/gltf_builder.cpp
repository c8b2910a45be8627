#include "gltf_builder.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace hatch::test {

namespace {

std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t a = bytes[i];
        const uint32_t b = i + 1 < bytes.size() ? bytes[i + 1] : 0;
        const uint32_t c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const uint32_t triple = (a << 16) | (b << 8) | c;
        out.push_back(kDigits[(triple >> 18) & 63]);
        out.push_back(kDigits[(triple >> 12) & 63]);
        out.push_back(i + 1 < bytes.size() ? kDigits[(triple >> 6) & 63] : '=');
        out.push_back(i + 2 < bytes.size() ? kDigits[triple & 63] : '=');
    }
    return out;
}

size_t components(const std::string& type) {
    if (type == "VEC2")
        return 2;
    if (type == "VEC3")
        return 3;
    if (type == "VEC4")
        return 4;
    if (type == "MAT4")
        return 16;
    return 1;
}

std::string number(float v) {
    std::string text = std::to_string(v);
    return text;
}

} // namespace

uint32_t GltfBuilder::add(const void* data, size_t bytes, size_t count, uint32_t componentType,
                          const std::string& type, const std::string& extra) {
    while (buffer_.size() % 4 != 0)
        buffer_.push_back(0);
    const size_t offset = buffer_.size();
    buffer_.resize(offset + bytes);
    std::memcpy(buffer_.data() + offset, data, bytes);
    const auto view = uint32_t(views_.size());
    views_.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
                     ",\"byteLength\":" + std::to_string(bytes) + "}");
    accessors_.push_back("{\"bufferView\":" + std::to_string(view) + ",\"componentType\":" +
                         std::to_string(componentType) + ",\"count\":" + std::to_string(count) +
                         ",\"type\":\"" + type + "\"" + extra + "}");
    return uint32_t(accessors_.size() - 1);
}

uint32_t GltfBuilder::floats(const std::vector<float>& values, const std::string& type) {
    const size_t n = components(type);
    std::string extra;
    if (type == "VEC3" && !values.empty()) {
        float low[3], high[3];
        for (size_t c = 0; c < 3; ++c) {
            low[c] = std::numeric_limits<float>::max();
            high[c] = -low[c];
        }
        for (size_t i = 0; i < values.size(); ++i) {
            low[i % 3] = std::min(low[i % 3], values[i]);
            high[i % 3] = std::max(high[i % 3], values[i]);
        }
        extra = ",\"min\":[" + number(low[0]) + "," + number(low[1]) + "," + number(low[2]) +
                "],\"max\":[" + number(high[0]) + "," + number(high[1]) + "," + number(high[2]) +
                "]";
    }
    if (type == "SCALAR" && !values.empty()) { // animation input times need min and max
        const auto [low, high] = std::minmax_element(values.begin(), values.end());
        extra = ",\"min\":[" + number(*low) + "],\"max\":[" + number(*high) + "]";
    }
    return add(values.data(), values.size() * sizeof(float), values.size() / n, 5126, type, extra);
}

uint32_t GltfBuilder::indices(const std::vector<uint16_t>& values) {
    return add(values.data(), values.size() * sizeof(uint16_t), values.size(), 5123, "SCALAR", "");
}

uint32_t GltfBuilder::joints(const std::vector<uint8_t>& values) {
    return add(values.data(), values.size(), values.size() / 4, 5121, "VEC4", "");
}

std::string GltfBuilder::json(const std::string& body) const {
    std::string out = "{\"asset\":{\"version\":\"2.0\"}," + body +
                      ",\"buffers\":[{\"byteLength\":" + std::to_string(buffer_.size()) +
                      ",\"uri\":\"data:application/octet-stream;base64," + base64(buffer_) +
                      "\"}],\"bufferViews\":[";
    for (size_t i = 0; i < views_.size(); ++i)
        out += (i ? "," : "") + views_[i];
    out += "],\"accessors\":[";
    for (size_t i = 0; i < accessors_.size(); ++i)
        out += (i ? "," : "") + accessors_[i];
    return out + "]}\n";
}

std::string quadPrimitive(GltfBuilder& gltf, float z) {
    const uint32_t position = gltf.floats({-1, -1, z, 1, -1, z, 1, 1, z, -1, 1, z}, "VEC3");
    const uint32_t normal = gltf.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    const uint32_t uv = gltf.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
    const uint32_t index = gltf.indices({0, 1, 2, 0, 2, 3});
    return "\"attributes\":{\"POSITION\":" + std::to_string(position) +
           ",\"NORMAL\":" + std::to_string(normal) + ",\"TEXCOORD_0\":" + std::to_string(uv) +
           "},\"indices\":" + std::to_string(index);
}

} // namespace hatch::test
