// usageText: the --help listing, built from cliFlags() and specFields().
#include "cli_flags.hpp"
#include "cli_options.hpp"

#include "hatch/bake/spec_text.hpp"
#include "hatch/samples/usage.hpp"

namespace hatch::cli {

using samples::flagColumn;
using samples::UsageLine;
using samples::usageSection;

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
           usageSection("Options", general) +
           usageSection("TAM spec (defaults in parentheses)", spec) +
           "\n"
           "Exit status: 0 success, 1 runtime failure (no device, bake or write error),\n"
           "2 bad input (flags, spec, stroke image, output path).\n";
}

} // namespace hatch::cli
