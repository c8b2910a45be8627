// The command line of hatch-engine-integration.
#pragma once

#include "color_format.hpp"
#include "host_device.hpp"
#include "tam_source.hpp"

#include <string>
#include <vector>

namespace host {

enum class MeshChoice { Torus, Knot };

struct Options {
    std::string output = "engine_integration.png";
    uint32_t width = 320;
    uint32_t height = 240;
    uint32_t frames = 4;
    ColorChoice format = ColorChoice::Auto;
    DeviceChoice device = DeviceChoice::Auto;
    MeshChoice mesh = MeshChoice::Torus;
    TamRequest tam;
    bool validation = false;
    /// hatch draws in a pass of its own after the host's, instead of in the host's pass.
    bool separatePasses = false;
    bool help = false;
};

/// Parses argv[1…]. `--flag value` and `--flag=value` both work. Throws InputError naming
/// the flag on an unknown flag, a missing or malformed value, or a value out of range.
Options parseOptions(const std::vector<std::string>& args);

/// The --help text.
std::string usage();

} // namespace host
