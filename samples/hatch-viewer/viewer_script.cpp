// parseScript: lines split into words; each action checked by running it on scratch controls
// (script_actions.cpp), so a script that parses runs every action it names.
#include "viewer_script.hpp"

#include "script_actions.hpp"
#include "value_parse.hpp"

#include "hatch/bake/atomic_file.hpp"
#include "hatch/samples/failure.hpp"
#include "hatch/samples/message_text.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace hatch::viewer {

namespace {

constexpr uint32_t kMaxScriptFrame = 1000000;
constexpr size_t kMaxScriptBytes = 1u << 20;
constexpr size_t kMaxScriptLines = 100000;

std::vector<std::string> wordsOf(std::string_view line) {
    std::vector<std::string> words;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
            ++i;
        const size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t')
            ++i;
        if (i > start)
            words.emplace_back(line.substr(start, i - start));
    }
    return words;
}

} // namespace

Result<Script> parseScript(std::string_view text, const std::string& path) {
    Script script;
    script.path = path;
    const std::string file = samples::escapedText(path, samples::kMaxQuotedBytes);
    ViewerControls scratch = scratchControls();
    uint32_t lineNumber = 0;
    size_t start = 0;
    while (start <= text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos)
            end = text.size();
        std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++lineNumber;
        if (lineNumber > kMaxScriptLines)
            return makeError(file + ": more than " + std::to_string(kMaxScriptLines) + " lines");
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        if (const size_t hash = line.find('#'); hash != std::string_view::npos)
            line = line.substr(0, hash);
        std::vector<std::string> words = wordsOf(line);
        if (words.empty()) {
            if (end == text.size())
                break;
            continue;
        }
        const std::string where = file + ":" + std::to_string(lineNumber);
        auto frame = words[0] == "end" ? Result<uint32_t>(kLastFrame)
                                       : render_cli::parseCount(words[0], 0, kMaxScriptFrame);
        if (!frame)
            return makeError(where + ": the frame " + samples::quoted(words[0]) + ": " +
                             frame.error().message +
                             " (a line is 'FRAME ACTION ...', FRAME a number or 'end')");
        words.erase(words.begin());
        if (auto checked = runAction(words, scratch); !checked)
            return makeError(where + ": " + checked.error().message);
        script.actions.push_back({*frame, lineNumber, std::move(words), where});
        if (end == text.size())
            break;
    }
    std::stable_sort(
        script.actions.begin(), script.actions.end(),
        [](const ScriptAction& a, const ScriptAction& b) { return a.frame < b.frame; });
    return script;
}

Result<Script> readScript(const std::string& path) {
    const std::string file = samples::escapedText(path, samples::kMaxQuotedBytes);
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::status(path, ec)))
        return makeError(file + ": no such file");
    auto bytes = bake::readFile(path, kMaxScriptBytes);
    if (!bytes)
        return makeError(samples::escapedText(bytes.error().message));
    return parseScript(
        std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()), path);
}

} // namespace hatch::viewer
