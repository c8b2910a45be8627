// flagSections and findFlag: the sections of render_flags_*.cpp together.
#include "render_flags.hpp"

namespace hatch::render_cli {

const std::vector<FlagSection>& flagSections() {
    static const std::vector<FlagSection> sections = {
        {"Scene and output", outputFlags()},
        {"Camera and animation", cameraFlags()},
        {"Lights", lightFlags()},
        {"Shading (defaults in parentheses)", shadingFlags()},
        {"Model import (docs/import.md)", importFlags()},
    };
    return sections;
}

const RenderFlag* findFlag(std::string_view name) {
    for (const FlagSection& section : flagSections())
        for (const RenderFlag& flag : section.flags)
            if (flag.name == name)
                return &flag;
    return nullptr;
}

} // namespace hatch::render_cli
