// usageText: the --help listing, built from flagSections() and specFields().
#include "render_flags.hpp"
#include "render_options.hpp"

#include "hatch/bake/spec_text.hpp"

namespace hatch::render_cli {

namespace {

struct UsageLine {
    std::string flag; ///< "--key HINT"
    std::string help;
};

std::string flagColumn(const std::string& name, const std::string& hint) {
    return "--" + name + (hint.empty() ? "" : " " + hint);
}

constexpr size_t kHelpIndent = 6;
constexpr size_t kHelpWidth = 80;

/// `text` word-wrapped to kHelpWidth columns, every line indented by kHelpIndent.
std::string wrapped(const std::string& text) {
    const std::string indent(kHelpIndent, ' ');
    std::string out;
    std::string line;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find(' ', start);
        if (end == std::string::npos)
            end = text.size();
        const std::string word = text.substr(start, end - start);
        if (!line.empty() && indent.size() + line.size() + 1 + word.size() > kHelpWidth) {
            out += indent + line + "\n";
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
        start = end + 1;
    }
    return out + indent + line + "\n";
}

std::string section(const std::string& title, const std::vector<UsageLine>& lines) {
    std::string text = "\n" + title + ":\n";
    for (const UsageLine& line : lines)
        text += "  " + line.flag + "\n" + wrapped(line.help);
    return text;
}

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
        "usage: hatch-render [--mesh NAME] [--tam FILE.ktx2 | --<spec key> VALUE ...] [OPTIONS]\n"
        "\n"
        "Renders a mesh hatched with a Tonal Art Map on a Vulkan device, without a window,\n"
        "and writes the image as a PNG (and, with --frames, an animation as numbered PNGs\n"
        "and a GIF). Every flag takes its value as '--flag VALUE' or '--flag=VALUE'; a value\n"
        "that starts with '--' must use the '=' form.\n";
    for (const FlagSection& flags : flagSections()) {
        std::vector<UsageLine> lines;
        for (const RenderFlag& flag : flags.flags)
            lines.push_back({flagColumn(flag.name, flag.valueHint), flag.help});
        text += section(flags.title, lines);
    }
    std::vector<UsageLine> spec;
    for (const bake::SpecField& field : bake::specFields())
        spec.push_back({flagColumn(field.key, field.valueHint), specHelp(field)});
    text += section("TAM spec, for the TAM baked when there is no --tam (as in hatch-bake)", spec);
    return text + "\n"
                  "Exit status: 0 success, 1 runtime failure (no device, bake, render, "
                  "validation or\n"
                  "write error), 2 bad input (flags, values, --tam file, output path).\n";
}

} // namespace hatch::render_cli
