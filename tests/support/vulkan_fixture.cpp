#include "vulkan_fixture.hpp"

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace hatch::test {
namespace {

/// A context created on first use; a failure to create it is remembered and reported to every
/// caller.
struct LazyContext {
    LazyContext(bool synchronizationValidation) : synchronization(synchronizationValidation) {}
    LazyContext(const LazyContext&) = delete;
    LazyContext& operator=(const LazyContext&) = delete;
    // Under GPU-assisted validation the device is left to the process's exit: on lavapipe
    // (Mesa 22.3, layers 1.3.239) the layer crashes in its own vkDestroyDevice, inside the
    // driver, after every test has passed (docs/testing.md). Plain and synchronization
    // validation runs destroy it, and the layer checks that nothing was left alive.
    ~LazyContext() {
        if (gpuAssisted)
            (void)context.release();
    }

    bool synchronization = false;
    bool gpuAssisted = std::getenv("HATCH_GPU_ASSISTED_VALIDATION") != nullptr;
    bool tried = false;
    std::unique_ptr<HeadlessContext> context;
    std::string error;

    HeadlessContext& get(const char* what) {
        if (!tried) {
            tried = true;
            ContextOptions options;
            options.device = "lavapipe";
            options.validation = true;
            options.synchronizationValidation = synchronization;
            // A suite runs again with GPU-assisted validation (tests/CMakeLists.txt).
            options.gpuAssistedValidation = gpuAssisted;
            options.printDevice = false;
            auto created = HeadlessContext::create(options);
            if (created)
                context = std::make_unique<HeadlessContext>(std::move(created.value()));
            else
                error = created.error().message;
        }
        if (!context) // gtest reports the exception as a failure of the calling test
            throw std::runtime_error(std::string("cannot create the ") + what +
                                     " context: " + error);
        return *context;
    }
};

LazyContext& plainSlot() {
    static LazyContext slot{false};
    return slot;
}

LazyContext& syncSlot() {
    static LazyContext slot{true};
    return slot;
}

void reportMessages(HeadlessContext& context, const char* what) {
    const ValidationCounts counts = context.validation();
    if (counts.errors == 0 && counts.warnings == 0)
        return;
    std::string text;
    for (const std::string& message : counts.messages)
        text += "\n  " + message;
    ADD_FAILURE() << what << " context reported " << counts.errors << " validation error(s) and "
                  << counts.warnings << " warning(s):" << text;
}

} // namespace

HeadlessContext& lavapipeContext() {
    return plainSlot().get("validation");
}

HeadlessContext& syncValidationContext() {
    return syncSlot().get("synchronization-validation");
}

bake::GpuBaker& gpuBaker() {
    static std::unique_ptr<bake::GpuBaker> baker;
    static std::string error;
    if (!baker && error.empty()) {
        auto created = bake::GpuBaker::create(lavapipeContext().handles());
        if (created)
            baker = std::make_unique<bake::GpuBaker>(std::move(created.value()));
        else
            error = created.error().message;
    }
    if (!baker)
        throw std::runtime_error("cannot create the GPU baker: " + error);
    return *baker;
}

std::optional<bake::Tam> bakeOnCpu(const bake::TamSpec& spec) {
    auto profile = bake::resolveProfile(spec);
    if (!profile) {
        ADD_FAILURE() << "stroke profile: " << profile.error().message;
        return std::nullopt;
    }
    auto tam = bake::bakeCpu(spec, profile.value());
    if (!tam) {
        ADD_FAILURE() << "CPU bake: " << tam.error().message;
        return std::nullopt;
    }
    return std::move(tam.value());
}

std::optional<bake::Tam> bakeOnGpu(const bake::TamSpec& spec) {
    auto profile = bake::resolveProfile(spec);
    if (!profile) {
        ADD_FAILURE() << "stroke profile: " << profile.error().message;
        return std::nullopt;
    }
    auto tam = gpuBaker().bake(spec, profile.value());
    if (!tam) {
        ADD_FAILURE() << "GPU bake: " << tam.error().message;
        return std::nullopt;
    }
    return std::move(tam.value());
}

bake::TamSpec smallSpec(bake::HatchStyle style) {
    bake::TamSpec spec;
    spec.finestSize = 64;
    spec.levelCount = 3;
    spec.toneCount = 6;
    spec.candidates = 64;
    spec.candidatesDark = 64;
    spec.style = style;
    if (style == bake::HatchStyle::Custom)
        spec.layerAngles = {10.0, 70.0, 130.0};
    if (style == bake::HatchStyle::Stipple)
        spec.strokeWidth = 3.0; // 1.5 px dots would need ~1300 steps, 3 px dots ~300
    return spec;
}

void VulkanTest::SetUp() {
    // Only contexts that exist are touched, so a test that needs only one creates only one.
    if (plainSlot().context)
        plainSlot().context->clearValidation();
    if (syncSlot().context)
        syncSlot().context->clearValidation();
}

void VulkanTest::TearDown() {
    if (plainSlot().context)
        reportMessages(*plainSlot().context, "validation");
    if (syncSlot().context)
        reportMessages(*syncSlot().context, "synchronization-validation");
}

} // namespace hatch::test
