// outputPaths and prepareOutputDirectory: every output location is checked before baking.
#include "output_files.hpp"

#include <cerrno>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace hatch::cli {

namespace {

std::optional<CliFailure> createDirectory(const std::string& directory) {
    std::error_code ec;
    const fs::file_status status = fs::status(directory, ec);
    if (fs::exists(status)) {
        if (!fs::is_directory(status))
            return badInput("output directory " + quoted(directory) + " is not a directory");
        return std::nullopt;
    }
    ec.clear();
    fs::create_directories(directory, ec);
    if (ec)
        return badInput("cannot create output directory " + quoted(directory) + ": " +
                        ec.message());
    return std::nullopt;
}

/// Creates and removes a file in the directory: the only sure test of writability.
std::optional<CliFailure> probeWritable(const std::string& directory) {
    const std::string probe =
        (fs::path(directory) / (".hatch-bake-probe-" + std::to_string(::getpid()))).string();
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0)
        return badInput("cannot write to output directory " + quoted(directory) + ": " +
                        std::generic_category().message(errno));
    ::close(fd);
    ::unlink(probe.c_str());
    return std::nullopt;
}

/// A file output is replaceable unless a directory sits at its path.
std::optional<CliFailure> checkFileSlot(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec))
        return badInput("output path " + quoted(path) + " is a directory");
    return std::nullopt;
}

} // namespace

OutputPaths outputPaths(const CliOptions& options) {
    const fs::path dir(options.outDir);
    const auto in = [&](const std::string& suffix) {
        return (dir / (options.name + suffix)).string();
    };
    return {options.outDir,    in(".ktx2"),        in("_sheet.png"),
            in("_report.txt"), in("_report.json"), in("_cells")};
}

std::optional<CliFailure> prepareOutputDirectory(const OutputPaths& paths, bool cells) {
    if (auto failure = createDirectory(paths.directory))
        return failure;
    if (auto failure = probeWritable(paths.directory))
        return failure;
    for (const std::string* file :
         {&paths.ktx2, &paths.sheet, &paths.reportText, &paths.reportJson})
        if (auto failure = checkFileSlot(*file))
            return failure;
    std::error_code ec;
    if (cells && fs::exists(paths.cellsDir, ec) && !fs::is_directory(paths.cellsDir, ec))
        return badInput("cell directory " + quoted(paths.cellsDir) + " is not a directory");
    return std::nullopt;
}

} // namespace hatch::cli
