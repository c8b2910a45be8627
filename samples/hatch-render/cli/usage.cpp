// usageText: the --help listing, built from flagSections() and specFields().
#include "render_flags.hpp"
#include "render_options.hpp"

#include "hatch/bake/spec_text.hpp"
#include "hatch/samples/usage.hpp"

namespace hatch::render_cli {

using samples::flagColumn;
using samples::UsageLine;
using samples::usageSection;

namespace {

/// The field's help with the default of defaultRenderSpec(), which differs from TamSpec's.
std::string specHelp(const bake::SpecField& field) {
    std::string help = field.help;
    const size_t library = help.rfind(" (default: ");
    if (library != std::string::npos && help.ends_with(")"))
        help.resize(library);
    const std::string value = bake::getSpecField(defaultRenderSpec(), field.key);
    return help + " (default: " + (value.empty() ? "empty" : value) + ")";
}

} // namespace

std::string usageText() {
    std::string text =
        "usage: hatch-render [--scene FILE.json] [--mesh NAME | --model FILE]\n"
        "                    [--tam FILE.ktx2 | --<spec key> VALUE ...] [OPTIONS]\n"
        "\n"
        "Renders meshes and models hatched with a Tonal Art Map on a Vulkan device, without a\n"
        "window, and writes the image as a PNG (and, with --frames, an animation as numbered\n"
        "PNGs and a GIF). Every flag takes its value as '--flag VALUE' or '--flag=VALUE'; a\n"
        "value that starts with '--' must use the '=' form. Flags apply in order: a --scene\n"
        "file overrides the flags before it, and the flags after it override the file.\n";
    for (const FlagSection& flags : flagSections()) {
        std::vector<UsageLine> lines;
        for (const RenderFlag& flag : flags.flags)
            lines.push_back({flagColumn(flag.name, flag.valueHint), flag.help});
        text += usageSection(flags.title, lines);
    }
    std::vector<UsageLine> spec;
    for (const bake::SpecField& field : bake::specFields())
        spec.push_back({flagColumn(field.key, field.valueHint), specHelp(field)});
    text +=
        usageSection("TAM spec, for the TAM baked when there is no --tam (as in hatch-bake)", spec);
    return text + "\n"
                  "Exit status: 0 success, 1 runtime failure (no device, bake, render, "
                  "validation or\n"
                  "write error), 2 bad input (flags, values, --tam file, output path).\n";
}

} // namespace hatch::render_cli
