// HeadlessContext: a small caller of the library that creates its own Vulkan instance and
// device (no window). Samples and tests use it; an engine uses its own device instead.
#pragma once

#include "hatch/device.hpp"
#include "hatch/result.hpp"

#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace hatch {

struct ContextOptions {
    /// Which device: "lavapipe" / "cpu", "gpu" (first non-CPU device), "auto" (a GPU if
    /// there is one, else lavapipe), or a substring of the device name. The environment
    /// variable HATCH_DEVICE overrides "auto".
    std::string device = "auto";
    bool validation = false; ///< VK_LAYER_KHRONOS_validation + messenger
    bool synchronizationValidation = false;
    /// The validation layer's GPU-assisted validation (shaders instrumented to check their
    /// own descriptor and buffer accesses; one descriptor set binding is reserved for it, so
    /// maxBoundDescriptorSets drops by one). Implies validation.
    bool gpuAssistedValidation = false;
    bool printDevice = true; ///< print "hatch: using <device>" to stderr
};

/// Counts of validation messages seen by the debug-utils messenger.
struct ValidationCounts {
    uint32_t errors = 0;
    uint32_t warnings = 0;
    std::vector<std::string> messages; ///< the text of every warning and error
};

class HeadlessContext {
public:
    static Result<HeadlessContext> create(const ContextOptions& options = {});

    HeadlessContext(HeadlessContext&&) noexcept;
    HeadlessContext& operator=(HeadlessContext&&) noexcept;
    ~HeadlessContext();

    const DeviceHandles& handles() const;
    std::string deviceName() const;
    bool isCpuDevice() const;
    /// Whether samplerAnisotropy is enabled (RendererDesc::maxAnisotropy may exceed 1).
    bool hasAnisotropy() const;
    ValidationCounts validation() const;
    void clearValidation();

    struct State; ///< implementation detail (public so the messenger callback can reach it)

private:
    explicit HeadlessContext(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
};

} // namespace hatch
