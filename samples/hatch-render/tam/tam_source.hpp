// Where the TAM comes from: a --tam file, read and checked before any device work, or a
// bake of the spec flags on the render device.
#pragma once

#include "render_failure.hpp"
#include "render_options.hpp"

#include "hatch/bake/stroke_profile.hpp"
#include "hatch/bake/tam.hpp"
#include "hatch/device.hpp"

#include <optional>
#include <variant>

namespace hatch::render_cli {

/// Exactly one of `loaded` and `profile` is set.
struct TamInput {
    std::optional<bake::Tam> loaded;            ///< from --tam
    std::optional<bake::StrokeProfile> profile; ///< to bake options.spec with
    /// The scene's named TAMs (RenderOptions::tams), in order, each loaded or to bake.
    std::vector<TamInput> named;
};

/// Reads and checks --tam, or resolves the stroke profile of the spec to bake; the same for
/// each named TAM. Every failure is bad input.
std::variant<TamInput, RenderFailure> prepareTam(const RenderOptions& options);

/// Bakes `spec` with the GPU baker on `device` (the baker's resources are gone on return).
std::variant<bake::Tam, RenderFailure>
bakeTam(const DeviceHandles& device, const bake::TamSpec& spec, const bake::StrokeProfile& profile);

} // namespace hatch::render_cli
