// Vulkan for tests: process-wide headless contexts on lavapipe with validation, a fixture that
// fails a test on any validation message (docs/testing.md), and small bake specs.
#pragma once

#include "hatch/bake/gpu_baker.hpp"
#include "hatch/bake/tam_spec.hpp"
#include "hatch/context.hpp"

#include <gtest/gtest.h>

#include <optional>

namespace hatch::test {

/// lavapipe with VK_LAYER_KHRONOS_validation and a debug-utils messenger. Created on first use,
/// kept for the whole process. Throws (gtest fails the calling test) when it cannot be created.
HeadlessContext& lavapipeContext();

/// lavapipe with validation and synchronization validation enabled.
HeadlessContext& syncValidationContext();

/// A GpuBaker on lavapipeContext(), created on first use. Throws when it cannot be created.
bake::GpuBaker& gpuBaker();

/// Bakes `spec` with its resolved profile (resolveProfile) on the CPU reference baker or on
/// gpuBaker(). Fails the calling test non-fatally and returns nullopt on an error.
std::optional<bake::Tam> bakeOnCpu(const bake::TamSpec& spec);
std::optional<bake::Tam> bakeOnGpu(const bake::TamSpec& spec);

/// A quick spec of `style`: finest 64 px, 3 TAM levels, 6 tones, 64 candidates per step (all
/// tones); custom uses layer angles 10°, 70°, 130°; stipple uses 3 px dots (1.5 px dots need
/// four times the steps, too slow for lavapipe in tests).
bake::TamSpec smallSpec(bake::HatchStyle style);

/// Clears the validation counts of both contexts before a test and fails the test if either
/// reported a warning or an error during it.
class VulkanTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    /// The validated lavapipe context (lavapipeContext()).
    HeadlessContext& context() { return lavapipeContext(); }
};

} // namespace hatch::test
