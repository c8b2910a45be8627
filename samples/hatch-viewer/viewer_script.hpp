// Script files of timed actions for non-interactive runs (--script FILE): one action a line,
// "FRAME ACTION ARGUMENTS", applied before frame FRAME (0-based) is drawn; FRAME "end": before
// the last frame of a --frames run. The format and every
// action: docs/viewer.md "Script files".
#pragma once

#include "hatch/result.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hatch::viewer {

/// ScriptAction::frame of an "end" line: the run's last frame (--frames), after every other
/// action and once a re-bake they started has swapped in.
inline constexpr uint32_t kLastFrame = UINT32_MAX;

struct ScriptAction {
    uint32_t frame = 0;             ///< or kLastFrame
    uint32_t line = 0;              ///< 1-based, for messages
    std::vector<std::string> words; ///< the action and its arguments ("set", "camera", …)
    std::string where;              ///< "FILE:LINE" (escaped), for messages
};

/// The actions in frame order (actions of one frame in file order).
struct Script {
    std::string path;
    std::vector<ScriptAction> actions;
};

/// Parses a script's text. Every action, its arguments and their values are checked here
/// (an object or light index only when it runs, against the scene then shown); the first
/// error is "FILE:LINE: MESSAGE", with the file name and any quoted text escaped.
Result<Script> parseScript(std::string_view text, const std::string& path);

/// Reads (a regular file of at most 1 MiB) and parses the script at `path`.
Result<Script> readScript(const std::string& path);

} // namespace hatch::viewer
