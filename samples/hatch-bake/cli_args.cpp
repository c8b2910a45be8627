// parseCommandLine: flags to CliOptions. Two passes: the flags are split into (name, value)
// pairs first, so --spec FILE is loaded before any other flag applies, wherever it appears.
#include "cli_flags.hpp"
#include "cli_options.hpp"

#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/contact_sheet.hpp"
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/spec_text.hpp"
#include "hatch/samples/flag_split.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <vector>

namespace hatch::cli {

namespace {

using samples::FlagValue;

bool isSpecKey(std::string_view name) {
    for (const bake::SpecField& field : bake::specFields())
        if (field.key == name)
            return true;
    return false;
}

/// nullopt: not a flag of hatch-bake; true: takes a value; false: a switch.
std::optional<bool> takesValue(std::string_view name) {
    if (isSpecKey(name))
        return true;
    for (const CliFlag& flag : cliFlags())
        if (flag.name == name)
            return !flag.valueHint.empty();
    return std::nullopt;
}

/// A spec text file is small; a KTX2 file (whose spec is re-baked) may be a large TAM.
constexpr uint64_t kMaxSpecTextBytes = uint64_t(1) << 20;

bool startsWithKtx2Identifier(std::span<const uint8_t> bytes) {
    return bytes.size() >= bake::kKtx2Identifier.size() &&
           std::equal(bake::kKtx2Identifier.begin(), bake::kKtx2Identifier.end(), bytes.begin());
}

std::optional<CliFailure> loadSpecFile(const std::string& path, bake::TamSpec& spec) {
    auto bytes = bake::readFile(path, bake::kMaxKtx2Bytes);
    if (!bytes)
        return badInput("--spec: " + bytes.error().message);
    std::string text;
    // A baked TAM carries its spec: --spec tam.ktx2 re-bakes it.
    if (startsWithKtx2Identifier(*bytes)) {
        auto ktx = bake::decodeKtx2(*bytes);
        if (!ktx)
            return badInput("--spec " + quoted(path) +
                            ": not a valid KTX2 file: " + ktx.error().message);
        auto recorded = bake::ktx2Value(*ktx, bake::kKtx2SpecKey);
        if (!recorded)
            return badInput("--spec " + quoted(path) + ": the KTX2 file has no " +
                            std::string(bake::kKtx2SpecKey) + " entry");
        text = *recorded;
    } else if (bytes->size() > kMaxSpecTextBytes) {
        return badInput("--spec " + quoted(path) + ": a spec text file of " +
                        std::to_string(bytes->size()) + " bytes is larger than the limit of " +
                        std::to_string(kMaxSpecTextBytes));
    } else {
        text.assign(reinterpret_cast<const char*>(bytes->data()), bytes->size());
    }
    auto parsed = bake::specFromText(text);
    if (!parsed)
        return badInput("--spec " + quoted(path) + ": " + parsed.error().message);
    spec = std::move(*parsed);
    return std::nullopt;
}

std::optional<CliFailure> checkName(const std::string& name) {
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
        return badInput("--name " + quoted(name) + " must be a plain file name (no '/')");
    return std::nullopt;
}

std::optional<CliFailure> parseSheetTile(const std::string& text, uint32_t& tile) {
    uint32_t value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || value < 1 ||
        value > bake::kMaxSheetTile)
        return badInput("--sheet-tile " + quoted(text) + " is not an integer in 1.." +
                        std::to_string(bake::kMaxSheetTile));
    tile = value;
    return std::nullopt;
}

/// Applies one flag other than --spec, --help and --version.
std::optional<CliFailure> applyFlag(const FlagValue& flag, CliOptions& options) {
    if (isSpecKey(flag.name)) {
        if (auto set = bake::setSpecField(options.spec, flag.name, flag.value); !set)
            return badInput("--" + set.error().message);
        return std::nullopt;
    }
    if (flag.name == "out") {
        if (flag.value.empty())
            return badInput("--out needs a directory");
        options.outDir = flag.value;
    } else if (flag.name == "name") {
        if (auto failure = checkName(flag.value))
            return failure;
        options.name = flag.value;
    } else if (flag.name == "device") {
        if (flag.value.empty())
            return badInput("--device needs auto, lavapipe, gpu or a device name");
        options.device = flag.value;
    } else if (flag.name == "sheet-tile") {
        return parseSheetTile(flag.value, options.sheetTile);
    } else if (flag.name == "cpu") {
        options.cpu = true;
    } else if (flag.name == "cells") {
        options.cells = true;
    } else if (flag.name == "validation") {
        options.validation = true;
    } else if (flag.name == "quiet") {
        options.quiet = true;
    }
    return std::nullopt;
}

} // namespace

std::variant<ParsedCommandLine, CliFailure>
parseCommandLine(std::span<const std::string_view> args) {
    // --spec first, whatever its place: the other flags change the spec it loads.
    auto apply = [](std::span<const FlagValue> flags,
                    CliOptions& options) -> std::optional<CliFailure> {
        const FlagValue* specFile = nullptr;
        for (const FlagValue& flag : flags) {
            if (flag.name != "spec")
                continue;
            if (specFile)
                return badInput("--spec is given more than once");
            specFile = &flag;
        }
        if (specFile)
            if (auto failure = loadSpecFile(specFile->value, options.spec))
                return failure;
        for (const FlagValue& flag : flags)
            if (flag.name != "spec")
                if (auto failure = applyFlag(flag, options))
                    return failure;
        return std::nullopt;
    };
    return samples::parseCommandLineWith<ParsedCommandLine>(
        args, takesValue, CliCommand::Help, CliCommand::Version, apply,
        [](CliOptions&) { return std::optional<CliFailure>(); });
}

} // namespace hatch::cli
