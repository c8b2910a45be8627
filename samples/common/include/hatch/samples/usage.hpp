// The --help listing: sections of flags, each flag with its help word-wrapped below it.
#pragma once

#include <string>
#include <vector>

namespace hatch::samples {

struct UsageLine {
    std::string flag; ///< "--key HINT"
    std::string help;
};

/// "--name HINT", or "--name" for a switch (empty hint).
std::string flagColumn(const std::string& name, const std::string& hint);

/// "\nTITLE:\n", then per line "  FLAG\n" and the help wrapped to 80 columns, indented by 6.
std::string usageSection(const std::string& title, const std::vector<UsageLine>& lines);

} // namespace hatch::samples
