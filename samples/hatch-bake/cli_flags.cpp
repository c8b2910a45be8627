// The table of hatch-bake's own flags.
#include "cli_flags.hpp"

#include "hatch/bake/contact_sheet.hpp"

namespace hatch::cli {

const std::vector<CliFlag>& cliFlags() {
    static const std::vector<CliFlag> flags = {
        {"spec", "FILE",
         "load a spec before applying the other flags: a text file of key=value lines, or a "
         "baked .ktx2 (its hatch.spec entry, to re-bake it)"},
        {"out", "DIR", "output directory, created if missing (default: out)"},
        {"name", "NAME", "file stem of the outputs (default: tam)"},
        {"device", "auto|lavapipe|gpu|NAME",
         "Vulkan device; NAME is a substring of the device name; HATCH_DEVICE overrides auto "
         "(default: auto)"},
        {"cpu", "", "bake with the CPU reference baker instead of Vulkan"},
        {"validation", "", "enable the Vulkan validation layers; validation errors fail the bake"},
        {"cells", "", "also write every cell as a PNG into DIR/NAME_cells/"},
        {"sheet-tile", "N",
         "repeat each contact sheet cell NxN to show the tiling (1.." +
             std::to_string(bake::kMaxSheetTile) + ", default: 1)"},
        {"quiet", "", "no progress display"},
        {"help", "", "print this help and exit"},
        {"version", "", "print the version and exit"},
    };
    return flags;
}

} // namespace hatch::cli
