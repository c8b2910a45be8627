// runBake: picks the baker, creates the Vulkan context for the GPU one.
#include "bake_runner.hpp"

#include "hatch/bake/gpu_baker.hpp"
#include "hatch/samples/context.hpp"

namespace hatch::cli {

namespace {

std::variant<bake::Tam, CliFailure> bakeOnGpu(const CliOptions& options,
                                              const bake::StrokeProfile& profile,
                                              const bake::ProgressCallback& progress) {
    auto context = samples::createContext(options.device, options.validation);
    if (!context)
        return runtimeError(context.error().message);

    std::variant<bake::Tam, CliFailure> outcome = runtimeError("bake did not run");
    {
        // The baker's resources go before the context that owns the device.
        auto baker = bake::GpuBaker::create(context->handles());
        if (!baker)
            return runtimeError(baker.error().message);
        auto tam = baker->bake(options.spec, profile, progress);
        if (!tam)
            return runtimeError(tam.error().message);
        if (tam->device.empty())
            tam->device = context->deviceName();
        outcome = std::move(*tam);
    }
    // With --validation, any validation warning or error fails the bake (nothing is written).
    const hatch::ValidationCounts counts = context->validation();
    if (const uint32_t problems = counts.errors + counts.warnings; problems > 0)
        return runtimeError(std::to_string(counts.errors) + " Vulkan validation error(s) and " +
                            std::to_string(counts.warnings) + " warning(s) during the bake");
    return outcome;
}

} // namespace

std::variant<bake::Tam, CliFailure> runBake(const CliOptions& options,
                                            const bake::StrokeProfile& profile,
                                            const bake::ProgressCallback& progress) {
    if (!options.cpu)
        return bakeOnGpu(options, profile, progress);
    auto tam = bake::bakeCpu(options.spec, profile, progress);
    if (!tam)
        return runtimeError(tam.error().message);
    return std::move(*tam);
}

} // namespace hatch::cli
