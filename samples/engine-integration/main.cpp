// hatch-engine-integration: a stand-in host engine that embeds hatch through its public API
// only (docs/embedding.md walks through it). Exit codes: 0 success, 1 runtime failure or
// validation messages, 2 bad arguments.
#include "cli_options.hpp"
#include "engine_run.hpp"
#include "host_error.hpp"
#include "png_output.hpp"
#include "validation_log.hpp"

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadArguments = 2;

void printError(const char* message) {
    std::fprintf(stderr, "hatch-engine-integration: %s\n", message);
}

/// Validation messages were printed as they came; this sums them up.
bool reportValidation(const host::ValidationLog& log) {
    const auto counts = log.counts();
    if (counts.errors == 0 && counts.warnings == 0)
        return true;
    std::fprintf(stderr,
                 "hatch-engine-integration: validation reported %u error(s) and %u "
                 "warning(s)\n",
                 counts.errors, counts.warnings);
    return false;
}

int run(const std::vector<std::string>& args) {
    host::Options options;
    try {
        options = host::parseOptions(args);
    } catch (const host::InputError& e) {
        printError(e.what());
        return kExitBadArguments;
    }
    if (options.help) {
        std::fputs(host::usage().c_str(), stdout);
        return kExitOk;
    }

    host::ValidationLog validation; // outlives the instance, whose destruction may report
    host::RunSummary summary;
    try {
        summary = host::runEngine(options, validation);
    } catch (const host::InputError& e) {
        printError(e.what());
        reportValidation(validation);
        return kExitBadArguments;
    } catch (const std::exception& e) {
        printError(e.what());
        reportValidation(validation);
        return kExitFailure;
    }
    // Everything Vulkan is destroyed by now, so the layers have reported all they will.
    if (!reportValidation(validation))
        return kExitFailure; // and nothing written
    try {
        host::writePng(options.output, options.width, options.height, summary.rgb);
    } catch (const std::exception& e) {
        printError(e.what());
        return kExitFailure;
    }
    std::printf("%u frames of %ux%u %s + %s on %s, TAM %s: wrote %s\n", summary.frames,
                options.width, options.height, summary.colorFormat.c_str(),
                summary.depthFormat.c_str(), summary.device.c_str(), summary.tam.c_str(),
                options.output.c_str());
    return kExitOk;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const std::exception& e) { // e.g. std::bad_alloc outside the run itself
        printError(e.what());
        return kExitFailure;
    }
}
