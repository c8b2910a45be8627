// MappedFile: a regular file's bytes mapped read-only, for the model pre-scan (no copy of a
// file that may be 1 GiB).
#pragma once

#include "hatch/result.hpp"

#include <cstdint>
#include <span>
#include <string>

namespace hatch::assets {

class MappedFile {
public:
    /// Maps the regular file at `path` (opened without waiting on a FIFO, which is refused).
    static Result<MappedFile> open(const std::string& path);

    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&&) = delete;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    ~MappedFile();

    std::span<const uint8_t> bytes() const { return {data_, size_}; }

private:
    MappedFile(const uint8_t* data, size_t size) : data_(data), size_(size) {}
    const uint8_t* data_ = nullptr;
    size_t size_ = 0;
};

} // namespace hatch::assets
