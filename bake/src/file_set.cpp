// FileSet::commit: missing folders, unpredictable O_EXCL | O_NOFOLLOW temporaries, backups of
// the earlier files, renames, and the undoing of all of it on a failure.
#include "hatch/bake/file_set.hpp"

#include <cerrno>
#include <climits>
#include <filesystem>
#include <map>
#include <system_error>

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace hatch::bake {

namespace {

std::string reason(int error) {
    return std::generic_category().message(error);
}

/// A file descriptor, closed on destruction.
class Fd {
public:
    explicit Fd(int fd = -1) : fd_(fd) {}
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    Fd(Fd&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
    Fd& operator=(Fd&& other) noexcept {
        std::swap(fd_, other.fd_);
        return *this;
    }
    ~Fd() {
        if (fd_ >= 0)
            ::close(fd_);
    }
    int get() const { return fd_; }
    /// Closes now; returns errno of a failed close, else 0.
    int close() {
        const int fd = fd_;
        fd_ = -1;
        return fd >= 0 && ::close(fd) != 0 ? errno : 0;
    }

private:
    int fd_;
};

/// ".hatch-<16 random hex digits>.tmp": unpredictable, and short enough for any file name.
Result<std::string> randomName(std::string_view kind) {
    uint8_t random[8];
    size_t got = 0;
    while (got < sizeof random) {
        const ssize_t n = ::getrandom(random + got, sizeof random - got, 0);
        if (n < 0 && errno != EINTR)
            return makeError("cannot make a temporary file name: " + reason(errno));
        if (n > 0)
            got += size_t(n);
    }
    static constexpr char kHex[] = "0123456789abcdef";
    std::string name = ".hatch-";
    for (uint8_t b : random) {
        name.push_back(kHex[b >> 4]);
        name.push_back(kHex[b & 15]);
    }
    return name.append(kind);
}

/// The permissions a plain created file gets: 0666 less the umask.
mode_t fileMode() {
    const mode_t mask = ::umask(022);
    ::umask(mask);
    return 0666 & ~mask;
}

int writeAll(int fd, std::span<const uint8_t> bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return errno;
        }
        done += size_t(n);
    }
    return 0;
}

/// One file on its way into place.
struct Staged {
    int dir = -1;          ///< the folder's descriptor (owned by Commit::folders_)
    std::string name;      ///< the target's file name in the folder
    std::string path;      ///< the target as the caller gave it
    std::string temporary; ///< written, not yet renamed
    std::string backup;    ///< a hard link to the earlier file, if there was one
    bool existed = false;  ///< the target existed before commit()
    bool renamed = false;
};

/// The state of one commit(), undone by the destructor unless done() was called.
class Commit {
public:
    ~Commit() {
        for (auto it = staged_.rbegin(); it != staged_.rend(); ++it) {
            Staged& s = *it;
            if (!s.temporary.empty() && !s.renamed)
                ::unlinkat(s.dir, s.temporary.c_str(), 0);
            if (done_) {
                if (!s.backup.empty())
                    ::unlinkat(s.dir, s.backup.c_str(), 0);
                continue;
            }
            if (s.renamed) {
                if (!s.backup.empty())
                    ::renameat(s.dir, s.backup.c_str(), s.dir, s.name.c_str());
                else if (!s.existed)
                    ::unlinkat(s.dir, s.name.c_str(), 0);
            } else if (!s.backup.empty()) {
                ::unlinkat(s.dir, s.backup.c_str(), 0);
            }
        }
        folders_.clear();
        if (!done_)
            for (auto it = created_.rbegin(); it != created_.rend(); ++it)
                ::rmdir(it->c_str());
    }

    /// Creates the folder (and its missing parents) if asked to, and returns its descriptor;
    /// errors name `path`, the file to be written there.
    Result<int> folder(const fs::path& directory, bool create, const std::string& path) {
        const std::string key = directory.string();
        if (auto found = folders_.find(key); found != folders_.end())
            return found->second.get();
        if (create)
            if (auto made = makeFolders(directory); !made)
                return made.error();
        Fd fd(::open(key.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
        if (fd.get() < 0)
            return makeError("cannot write '" + path + "': " + reason(errno));
        const int raw = fd.get();
        folders_.emplace(key, std::move(fd));
        return raw;
    }

    Staged& stage(Staged s) { return staged_.emplace_back(std::move(s)); }
    std::vector<Staged>& staged() { return staged_; }
    void done() { done_ = true; }

private:
    Result<void> makeFolders(const fs::path& directory) {
        std::vector<fs::path> missing;
        for (fs::path p = directory; !p.empty(); p = p.parent_path()) {
            struct stat st {};
            if (::lstat(p.c_str(), &st) == 0)
                break;
            if (errno != ENOENT)
                return makeError("cannot create the folder '" + p.string() + "': " + reason(errno));
            missing.insert(missing.begin(), p);
            if (p.parent_path() == p)
                break;
        }
        for (const fs::path& p : missing) {
            if (::mkdir(p.c_str(), 0777) != 0)
                return makeError("cannot create the folder '" + p.string() + "': " + reason(errno));
            created_.push_back(p.string());
        }
        return {};
    }

    std::map<std::string, Fd> folders_;
    std::vector<std::string> created_; ///< outermost first
    std::vector<Staged> staged_;
    bool done_ = false;
};

Result<void> writeTemporary(Staged& s, std::span<const uint8_t> bytes, mode_t mode) {
    const auto fail = [&](int error) {
        return makeError("cannot write '" + s.path + "': " + reason(error));
    };
    for (int attempt = 0;; ++attempt) {
        auto name = randomName(".tmp");
        if (!name)
            return name.error();
        Fd fd(::openat(s.dir, name->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                       0600));
        if (fd.get() < 0) {
            if (errno == EEXIST && attempt < 8)
                continue;
            return fail(errno);
        }
        s.temporary = *name;
        if (const int error = writeAll(fd.get(), bytes); error != 0)
            return fail(error);
        if (::fchmod(fd.get(), mode) != 0)
            return fail(errno);
        if (const int error = fd.close(); error != 0)
            return fail(error);
        return {};
    }
}

/// Links an existing regular target to a backup name; a directory there is an error.
Result<void> backUp(Staged& s) {
    struct stat st {};
    if (::fstatat(s.dir, s.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
        if (errno == ENOENT)
            return {};
        return makeError("cannot write '" + s.path + "': " + reason(errno));
    }
    s.existed = true;
    if (S_ISDIR(st.st_mode))
        return makeError("cannot write '" + s.path + "': it is a directory");
    auto name = randomName(".old");
    if (!name)
        return name.error();
    // Without hard links (some file systems) there is no backup; the rename still replaces
    // the file atomically.
    if (::linkat(s.dir, s.name.c_str(), s.dir, name->c_str(), 0) == 0)
        s.backup = *name;
    return {};
}

} // namespace

Result<void> FileSet::add(const std::string& path, std::vector<uint8_t> bytes) {
    if (path.empty())
        return makeError("an output path is empty");
    for (const Entry& e : entries_)
        if (e.path == path)
            return makeError("'" + path + "' is written twice");
    entries_.push_back({path, std::move(bytes)});
    return {};
}

Result<void> FileSet::add(const std::string& path, std::string_view text) {
    return add(path, std::vector<uint8_t>(text.begin(), text.end()));
}

std::vector<std::string> FileSet::paths() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_)
        out.push_back(e.path);
    return out;
}

Result<void> FileSet::commit() {
    const mode_t mode = fileMode();
    Commit commit;
    for (const Entry& e : entries_) {
        const fs::path target(e.path);
        const std::string name = target.filename().string();
        if (name.empty() || name == "." || name == "..")
            return makeError("'" + e.path + "' is not a file name");
        if (name.size() > NAME_MAX)
            return makeError("the file name of '" + e.path + "' is longer than " +
                             std::to_string(NAME_MAX) + " bytes");
        auto dir = commit.folder(target.has_parent_path() ? target.parent_path() : fs::path("."),
                                 createFolders_, e.path);
        if (!dir)
            return dir.error();
        Staged& s = commit.stage({*dir, name, e.path, {}, {}, false, false});
        if (auto written = writeTemporary(s, e.bytes, mode); !written)
            return written;
    }
    for (Staged& s : commit.staged())
        if (auto backed = backUp(s); !backed)
            return backed;
    for (Staged& s : commit.staged()) {
        if (::renameat(s.dir, s.temporary.c_str(), s.dir, s.name.c_str()) != 0)
            return makeError("cannot write '" + s.path + "': " + reason(errno));
        s.renamed = true;
    }
    commit.done();
    return {};
}

} // namespace hatch::bake
