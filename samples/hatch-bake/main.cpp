// hatch-bake: bakes a Tonal Art Map from command-line flags and writes the KTX2, a contact
// sheet and the reports. Every input is checked before the bake; files are written after it.
#include "bake_runner.hpp"
#include "cli_options.hpp"
#include "output_files.hpp"
#include "progress_display.hpp"

#include "hatch/bake/report.hpp"
#include "hatch/samples/main_guard.hpp"
#include "hatch/samples/message_text.hpp"
#include "hatch/version.hpp"

#include <climits>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

using namespace hatch;
using namespace hatch::cli;

namespace {

int fail(const CliFailure& failure) {
    return samples::reportFailure("hatch-bake", failure);
}

/// Everything that can be checked without baking: the spec, the stroke image, the output
/// directory. Returns the stroke profile to bake with.
std::variant<bake::StrokeProfile, CliFailure> checkInputs(const CliOptions& options,
                                                          const OutputPaths& paths) {
    if (const std::string problem = bake::validate(options.spec); !problem.empty())
        return badInput(problem);
    auto profile = bake::resolveProfile(options.spec);
    if (!profile)
        return badInput(profile.error().message);
    if (auto failure = checkOutputPaths(paths, options.cells))
        return *failure;
    return std::move(*profile);
}

void printSummary(const bake::Tam& tam, const std::vector<std::string>& written) {
    std::fputs(bake::reportTable(tam).c_str(), stdout);
    std::printf("device: %s\n", tam.device.c_str());
    std::printf("bake time: %.3f s\n", tam.bakeSeconds);
    for (const std::string& path : written)
        std::printf("wrote %s\n", samples::escapedText(path, PATH_MAX).c_str());
}

int bakeAndWrite(const CliOptions& options) {
    const OutputPaths paths = outputPaths(options);
    auto checked = checkInputs(options, paths);
    if (auto* failure = std::get_if<CliFailure>(&checked))
        return fail(*failure);

    ProgressDisplay display(chooseProgressStyle(options.quiet));
    auto baked = runBake(options, std::get<bake::StrokeProfile>(checked),
                         [&display](const bake::BakeProgress& p) { display.update(p); });
    display.finish();
    if (auto* failure = std::get_if<CliFailure>(&baked))
        return fail(*failure);
    const bake::Tam& tam = std::get<bake::Tam>(baked);

    auto written = writeOutputs(tam, options, paths);
    if (auto* failure = std::get_if<CliFailure>(&written))
        return fail(*failure);
    printSummary(tam, std::get<std::vector<std::string>>(written));
    return kExitOk; // runMain checks that stdout was written
}

int run(const std::vector<std::string_view>& args) {
    auto parsed = parseCommandLine(args);
    if (auto* failure = std::get_if<CliFailure>(&parsed))
        return fail(*failure);
    const ParsedCommandLine& commandLine = std::get<ParsedCommandLine>(parsed);
    switch (commandLine.command) {
    case CliCommand::Help:
        std::fputs(usageText().c_str(), stdout);
        return kExitOk;
    case CliCommand::Version:
        std::printf("hatch-bake %s\n", versionString());
        return kExitOk;
    case CliCommand::Bake:
        break;
    }
    return bakeAndWrite(commandLine.options);
}

} // namespace

int main(int argc, char** argv) {
    return samples::runMain("hatch-bake", argc, argv, run);
}
