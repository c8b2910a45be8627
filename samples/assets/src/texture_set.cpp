// TextureSet: resolves a material's texture reference to an embedded texture or a file.
#include "texture_set.hpp"

#include "texture_decode.hpp"

#include "hatch/assets/confine.hpp"

#include <algorithm>

namespace fs = std::filesystem;

namespace hatch::assets {

namespace {

int hexDigit(char c) {
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

/// "a%20b.png" -> "a b.png" (glTF URIs are percent-encoded); invalid escapes stay as they are.
std::string percentDecoded(const std::string& text) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        const bool escape = text[i] == '%' && i + 2 < text.size() && hexDigit(text[i + 1]) >= 0 &&
                            hexDigit(text[i + 2]) >= 0;
        if (escape) {
            out.push_back(char(hexDigit(text[i + 1]) * 16 + hexDigit(text[i + 2])));
            i += 2;
        } else {
            out.push_back(text[i]);
        }
    }
    return out;
}

} // namespace

TextureSet::TextureSet(const aiScene& scene, fs::path modelPath, const LoadLimits& limits)
    : scene_(scene), modelPath_(std::move(modelPath)), maxSide_(limits.maxTextureSide),
      bytesLeft_(limits.maxTextureBytes), baseDir_(limits.baseDir) {}

Result<uint32_t> TextureSet::indexOf(const std::string& reference) {
    if (auto found = indices_.find(reference); found != indices_.end())
        return found->second;
    auto texture = decode(reference);
    if (!texture)
        return texture.error();
    bytesLeft_ -= std::min<uint64_t>(bytesLeft_, texture->rgba.size());
    const auto index = uint32_t(textures_.size());
    textures_.push_back(std::move(*texture));
    indices_.emplace(reference, index);
    return index;
}

bool TextureSet::tolerable(const Error& error) {
    return error.code != ErrorCode::OutOfMemory && error.code != ErrorCode::InvalidState;
}

Result<Texture> TextureSet::decode(const std::string& reference) {
    const TextureBudget budget{maxSide_, bytesLeft_};
    const auto [embedded, index] = scene_.GetEmbeddedTextureAndIndex(reference.c_str());
    if (reference.starts_with("*") && !embedded)
        return makeError(std::string("texture '")
                             .append(reference)
                             .append("': the model has no such embedded texture"));
    if (embedded)
        return decodeEmbedded(*embedded, std::string("embedded #").append(std::to_string(index)),
                              budget);

    std::string relative = reference;
    std::replace(relative.begin(), relative.end(), '\\', '/'); // paths written on Windows
    if (relative.starts_with("file://"))
        relative.erase(0, 7);
    const fs::path folder = modelPath_.parent_path();
    fs::path file = (folder / relative).lexically_normal();
    std::error_code ec;
    if (!fs::exists(file, ec)) {
        const fs::path decoded = (folder / percentDecoded(relative)).lexically_normal();
        if (fs::exists(decoded, ec))
            file = decoded;
    }
    if (!baseDir_.empty() && !pathIsUnder(baseDir_, file))
        return makeError(ErrorCode::InvalidState, std::string("texture '")
                                                      .append(reference)
                                                      .append("': outside the base folder ")
                                                      .append(baseDir_.string()));
    return decodeImageFile(file, budget);
}

} // namespace hatch::assets
