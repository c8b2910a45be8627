// flagColumn and usageSection.
#include "hatch/samples/usage.hpp"

namespace hatch::samples {

namespace {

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

} // namespace

std::string flagColumn(const std::string& name, const std::string& hint) {
    return "--" + name + (hint.empty() ? "" : " " + hint);
}

std::string usageSection(const std::string& title, const std::vector<UsageLine>& lines) {
    std::string text = "\n" + title + ":\n";
    for (const UsageLine& line : lines)
        text += "  " + line.flag + "\n" + wrapped(line.help);
    return text;
}

} // namespace hatch::samples
