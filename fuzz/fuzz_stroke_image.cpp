// Fuzzes loadStrokeProfile (--stroke-image) with the bytes as a file: PNGs through libpng,
// every other format through OpenImageIO.
#include "hatch/bake/stroke_profile.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace {

/// One file for the whole run, rewritten for every input.
const std::string& scratchFile() {
    static const std::string path = [] {
        const char* dir = std::getenv("TMPDIR");
        return std::string(dir && *dir ? dir : "/tmp") + "/hatch-fuzz-stroke-" +
               std::to_string(::getpid()) + ".img";
    }();
    return path;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string& path = scratchFile();
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0)
        std::abort();
    size_t done = 0;
    while (done < size) {
        const ssize_t n = ::write(fd, data + done, size - done);
        if (n <= 0)
            std::abort();
        done += size_t(n);
    }
    ::close(fd);
    (void)hatch::bake::loadStrokeProfile(path);
    return 0;
}
