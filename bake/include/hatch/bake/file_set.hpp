// FileSet: a set of output files that replaces the user's files all together or not at all.
//
// Every file is first written to a temporary file in its target's folder, with a name no
// other process can predict (".hatch-<random>.tmp"), created with O_CREAT | O_EXCL |
// O_NOFOLLOW and mode 0600 (so a planted file or symlink is never followed or reused), and
// given its final mode (0666 less the umask) once written. commit() then renames every
// temporary over its target. Targets that existed are first hard-linked to a backup name, so
// that a rename failing midway puts the earlier files back: a failure anywhere leaves the
// user's earlier files byte-identical. Folders that do not exist are created by commit()
// (and removed again if it fails), never before: nothing is created until the work is done.
// Where a file system has no hard links, a rename failing midway cannot restore the earlier
// files; commit() still removes every temporary.
//
// Not fsync'ed: atomic against readers and crashes of this process, not against power loss.
#pragma once

#include "hatch/result.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hatch::bake {

class FileSet {
public:
    /// With `createFolders` false, a missing folder is an error instead.
    explicit FileSet(bool createFolders = true) : createFolders_(createFolders) {}
    FileSet(const FileSet&) = delete;
    FileSet& operator=(const FileSet&) = delete;
    FileSet(FileSet&&) = default;
    FileSet& operator=(FileSet&&) = default;

    /// Adds a file to write at `path`; nothing is written until commit(). A path given twice
    /// is an error.
    Result<void> add(const std::string& path, std::vector<uint8_t> bytes);
    Result<void> add(const std::string& path, std::string_view text);

    /// Creates the missing folders, writes every file to its temporary, then renames them all
    /// into place. On any failure every target keeps the content it had (or stays absent),
    /// the folders it created are removed, and the error names the path and the reason.
    Result<void> commit();

    /// The target paths, in the order they were added.
    std::vector<std::string> paths() const;

private:
    struct Entry {
        std::string path;
        std::vector<uint8_t> bytes;
    };
    std::vector<Entry> entries_;
    bool createFolders_ = true;
};

} // namespace hatch::bake
