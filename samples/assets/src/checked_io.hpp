// CheckedIOSystem: the files assimp opens itself (glTF buffers, OBJ material libraries, ...)
// go through this: only regular files (a FIFO would block the import, a device feed it
// forever), and with a base folder only files under it.
#pragma once

#include <assimp/DefaultIOSystem.h>

#include <filesystem>

namespace hatch::assets {

class CheckedIOSystem : public Assimp::DefaultIOSystem {
public:
    /// `baseDir` empty: files anywhere.
    explicit CheckedIOSystem(std::filesystem::path baseDir) : baseDir_(std::move(baseDir)) {}

    bool Exists(const char* file) const override;
    Assimp::IOStream* Open(const char* file, const char* mode = "rb") override;

private:
    bool allowed(const char* file) const;
    std::filesystem::path baseDir_;
};

} // namespace hatch::assets
