// usageText: the --help listing, built from cliFlags() and specFields().
#include "cli_flags.hpp"
#include "cli_options.hpp"

#include "hatch/bake/spec_text.hpp"

namespace hatch::cli {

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

} // namespace

std::string usageText() {
    std::vector<UsageLine> general;
    for (const CliFlag& flag : cliFlags())
        general.push_back({flagColumn(flag.name, flag.valueHint), flag.help});
    std::vector<UsageLine> spec;
    for (const bake::SpecField& field : bake::specFields())
        spec.push_back({flagColumn(field.key, field.valueHint), field.help});

    return "usage: hatch-bake [--spec FILE] [--<spec key> VALUE ...] [OPTIONS]\n"
           "\n"
           "Bakes a Tonal Art Map for pen-and-ink hatching and writes DIR/NAME.ktx2,\n"
           "DIR/NAME_sheet.png, DIR/NAME_report.txt and DIR/NAME_report.json.\n"
           "Every flag takes its value as '--flag VALUE' or '--flag=VALUE'; a value that\n"
           "starts with '--' must use the '=' form.\n" +
           section("Options", general) + section("TAM spec (defaults in parentheses)", spec) +
           "\n"
           "Exit status: 0 success, 1 runtime failure (no device, bake or write error),\n"
           "2 bad input (flags, spec, stroke image, output path).\n";
}

} // namespace hatch::cli
