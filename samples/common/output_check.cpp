// checkOutputFile / checkOutputFolder.
#include "hatch/samples/output_check.hpp"

#include <cerrno>
#include <climits>
#include <cstdint>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <linux/magic.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <sys/statfs.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace hatch::samples {

namespace {

std::string reason(int error) {
    return std::generic_category().message(error);
}

/// Kernel and pseudo file systems: writing "files" there changes the system, not a file.
bool isPseudoFileSystem(const std::string& directory) {
    struct statfs info {};
    if (::statfs(directory.c_str(), &info) != 0)
        return false;
    constexpr unsigned long kCgroup2 = 0x63677270, kTracefs = 0x74726163, kBpf = 0xcafe4a11,
                            kConfigfs = 0x62656570, kEfivarfs = 0xde5e81e4,
                            kSecurityfs = 0x73636673, kPstore = 0x6165676C;
    switch (static_cast<unsigned long>(info.f_type)) {
    case PROC_SUPER_MAGIC:
    case SYSFS_MAGIC:
    case CGROUP_SUPER_MAGIC:
    case DEBUGFS_MAGIC:
    case DEVPTS_SUPER_MAGIC:
    case kCgroup2:
    case kTracefs:
    case kBpf:
    case kConfigfs:
    case kEfivarfs:
    case kSecurityfs:
    case kPstore:
        return true;
    default:
        return false;
    }
}

std::string probeName() {
    uint8_t random[8] = {};
    if (::getrandom(random, sizeof random, GRND_NONBLOCK) != sizeof random)
        for (size_t i = 0; i < sizeof random; ++i)
            random[i] = uint8_t(::getpid() >> (8 * (i % 4)));
    std::string name = ".hatch-probe-";
    static constexpr char kHex[] = "0123456789abcdef";
    for (uint8_t b : random) {
        name.push_back(kHex[b >> 4]);
        name.push_back(kHex[b & 15]);
    }
    return name;
}

std::optional<Failure> checkLengths(const std::string& path) {
    if (path.size() > PATH_MAX - 1)
        return badInput("output path " + quoted(path) + " is longer than " +
                        std::to_string(PATH_MAX - 1) + " bytes");
    for (const fs::path& component : fs::path(path))
        if (component.native().size() > NAME_MAX)
            return badInput("output path " + quoted(path) + ": the name " +
                            quoted(component.native()) + " is longer than " +
                            std::to_string(NAME_MAX) + " bytes");
    return std::nullopt;
}

} // namespace

std::optional<Failure> checkOutputFile(const std::string& path) {
    if (auto failure = checkLengths(path))
        return failure;
    std::error_code ec;
    if (fs::is_directory(path, ec))
        return badInput("output path " + quoted(path) + " is a directory");
    return std::nullopt;
}

std::optional<Failure> checkOutputFolder(const std::string& directory) {
    if (auto failure = checkLengths(directory))
        return failure;
    fs::path existing = directory.empty() ? fs::path(".") : fs::path(directory);
    struct stat st {};
    while (::stat(existing.c_str(), &st) != 0) {
        if (errno != ENOENT)
            return badInput("cannot use output folder " + quoted(directory) + ": " + reason(errno));
        if (!existing.has_parent_path() || existing.parent_path() == existing) {
            existing = existing.is_absolute() ? existing.root_path() : fs::path(".");
            break;
        }
        existing = existing.parent_path();
    }
    if (::stat(existing.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        return badInput(existing == fs::path(directory)
                            ? "output folder " + quoted(directory) + " is not a directory"
                            : "cannot create output folder " + quoted(directory) + ": " +
                                  quoted(existing.string()) + " is not a directory");
    if (isPseudoFileSystem(existing.string()))
        return badInput("output folder " + quoted(directory) +
                        " is on a kernel file system (/proc, /sys, ...), not for files");
    const std::string probe = (existing / probeName()).string();
    const int fd =
        ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0)
        return badInput("cannot write to output folder " + quoted(existing.string()) + ": " +
                        reason(errno));
    ::close(fd);
    ::unlink(probe.c_str());
    return std::nullopt;
}

} // namespace hatch::samples
