// writeFileAtomically (a FileSet of one file) and readFile (regular files only, capped).
#include "hatch/bake/atomic_file.hpp"

#include "hatch/bake/file_set.hpp"

#include <algorithm>
#include <cerrno>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hatch::bake {

namespace {

std::string reason(int error) {
    return std::generic_category().message(error);
}

} // namespace

Result<void> writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes) {
    FileSet set(false);
    if (auto added = set.add(path, std::vector<uint8_t>(bytes.begin(), bytes.end())); !added)
        return added;
    return set.commit();
}

Result<void> writeFileAtomically(const std::string& path, std::string_view text) {
    return writeFileAtomically(
        path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

Result<uint64_t> regularFileSize(const std::string& path, uint64_t maxBytes) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        return makeError("cannot read '" + path + "': " + reason(errno));
    if (S_ISDIR(st.st_mode))
        return makeError("cannot read '" + path + "': it is a directory");
    if (!S_ISREG(st.st_mode))
        return makeError("cannot read '" + path + "': not a regular file");
    if (uint64_t(st.st_size) > maxBytes)
        return makeError("cannot read '" + path + "': " + std::to_string(st.st_size) +
                         " bytes is more than the limit of " + std::to_string(maxBytes));
    return uint64_t(st.st_size);
}

Result<std::vector<uint8_t>> readFile(const std::string& path, uint64_t maxBytes) {
    const auto fail = [&](const std::string& why) {
        return makeError("cannot read '" + path + "': " + why);
    };
    // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused just below).
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0)
        return fail(reason(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        return fail(reason(errno));
    if (S_ISDIR(st.st_mode))
        return fail("it is a directory");
    if (!S_ISREG(st.st_mode))
        return fail("not a regular file");
    if (uint64_t(st.st_size) > maxBytes)
        return fail(std::to_string(st.st_size) + " bytes is more than the limit of " +
                    std::to_string(maxBytes));
    std::vector<uint8_t> bytes(size_t(st.st_size));
    size_t done = 0;
    for (;;) {
        if (done == bytes.size()) {
            // The file may have grown since fstat: read on, one byte past the limit at most.
            if (bytes.size() > maxBytes)
                return fail("more than the limit of " + std::to_string(maxBytes) + " bytes");
            bytes.resize(std::min<uint64_t>(maxBytes + 1, bytes.size() + 65536));
        }
        const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return fail(reason(errno));
        }
        if (n == 0)
            break;
        done += size_t(n);
    }
    bytes.resize(done);
    return bytes;
}

} // namespace hatch::bake
