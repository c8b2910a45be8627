// writeFileAtomically / readFile on top of stdio and std::filesystem.
#include "hatch/bake/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include <unistd.h>

namespace hatch::bake {

namespace {

std::string reason(int error) {
    return std::generic_category().message(error);
}

std::string temporaryPath(const std::string& path) {
    static std::atomic<uint64_t> counter{0};
    return path + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" +
           std::to_string(counter.fetch_add(1));
}

/// Writes and closes; returns errno of the first failure, 0 on success.
int writeAll(const std::string& path, std::span<const uint8_t> bytes) {
    errno = 0;
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file)
        return errno ? errno : EIO;
    int error = 0;
    if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size())
        error = errno ? errno : EIO;
    if (std::fclose(file) != 0 && error == 0)
        error = errno ? errno : EIO;
    return error;
}

} // namespace

Result<void> writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes) {
    const std::string temporary = temporaryPath(path);
    if (const int error = writeAll(temporary, bytes); error != 0) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        return makeError("cannot write '" + path + "': " + reason(error));
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        return makeError("cannot write '" + path + "': " + ec.message());
    }
    return {};
}

Result<void> writeFileAtomically(const std::string& path, std::string_view text) {
    return writeFileAtomically(
        path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

Result<std::vector<uint8_t>> readFile(const std::string& path) {
    errno = 0;
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file)
        return makeError("cannot read '" + path + "': " + reason(errno ? errno : EIO));
    std::vector<uint8_t> bytes;
    uint8_t chunk[65536];
    size_t n = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, file)) > 0)
        bytes.insert(bytes.end(), chunk, chunk + n);
    const int error = std::ferror(file) ? (errno ? errno : EIO) : 0;
    std::fclose(file);
    if (error != 0)
        return makeError("cannot read '" + path + "': " + reason(error));
    return bytes;
}

} // namespace hatch::bake
