#include "cli_options.hpp"

#include "host_error.hpp"

#include <charconv>
#include <functional>
#include <map>

namespace host {

namespace {

[[noreturn]] void fail(const std::string& flag, const std::string& problem) {
    std::string message = flag;
    message += ": ";
    message += problem;
    throw InputError(message);
}

std::string quoted(const std::string& value) {
    std::string text = "'";
    text += value;
    text += "'";
    return text;
}

std::string nonEmpty(const std::string& flag, const std::string& value) {
    if (value.empty())
        fail(flag, "needs a non-empty value");
    return value;
}

uint32_t parseCount(const std::string& flag, const std::string& value, uint32_t min, uint32_t max) {
    uint32_t parsed = 0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), parsed);
    if (error != std::errc() || end != value.data() + value.size() || value.empty())
        fail(flag, quoted(value) + " is not a whole number");
    if (parsed < min || parsed > max) {
        std::string range = "must be ";
        range += std::to_string(min);
        range += "…";
        range += std::to_string(max);
        fail(flag, range);
    }
    return parsed;
}

template <class T>
T parseChoice(const std::string& flag, const std::string& value,
              const std::map<std::string, T>& choices) {
    if (const auto it = choices.find(value); it != choices.end())
        return it->second;
    std::string names;
    for (const auto& [name, _] : choices) {
        if (!names.empty())
            names += ", ";
        names += name;
    }
    fail(flag, quoted(value) + " is not one of " + names);
}

using Setter = std::function<void(Options&, const std::string& flag, const std::string& value)>;

const std::map<std::string, Setter>& valueFlags() {
    static const std::map<std::string, Setter> flags = {
        {"--output",
         [](Options& o, const std::string& f, const std::string& v) { o.output = nonEmpty(f, v); }},
        {"--width", [](Options& o, const std::string& f,
                       const std::string& v) { o.width = parseCount(f, v, 16, 4096); }},
        {"--height", [](Options& o, const std::string& f,
                        const std::string& v) { o.height = parseCount(f, v, 16, 4096); }},
        {"--frames", [](Options& o, const std::string& f,
                        const std::string& v) { o.frames = parseCount(f, v, 1, 1000); }},
        {"--format",
         [](Options& o, const std::string& f, const std::string& v) {
             o.format = parseChoice<ColorChoice>(f, v,
                                                 {{"auto", ColorChoice::Auto},
                                                  {"rgba16f", ColorChoice::Rgba16f},
                                                  {"bgra8", ColorChoice::Bgra8}});
         }},
        {"--device",
         [](Options& o, const std::string& f, const std::string& v) {
             o.device = parseChoice<DeviceChoice>(f, v,
                                                  {{"auto", DeviceChoice::Auto},
                                                   {"cpu", DeviceChoice::Cpu},
                                                   {"gpu", DeviceChoice::Gpu}});
         }},
        {"--mesh",
         [](Options& o, const std::string& f, const std::string& v) {
             o.mesh = parseChoice<MeshChoice>(
                 f, v, {{"torus", MeshChoice::Torus}, {"knot", MeshChoice::Knot}});
         }},
        {"--tam", [](Options& o, const std::string& f,
                     const std::string& v) { o.tam.path = nonEmpty(f, v); }},
        {"--tam-tones", [](Options& o, const std::string& f,
                           const std::string& v) { o.tam.tones = parseCount(f, v, 1, 64); }},
        {"--tam-size", [](Options& o, const std::string& f,
                          const std::string& v) { o.tam.size = parseCount(f, v, 16, 1024); }},
    };
    return flags;
}

} // namespace

Options parseOptions(const std::vector<std::string>& args) {
    Options options;
    for (size_t i = 0; i < args.size(); ++i) {
        std::string flag = args[i];
        if (flag == "--help" || flag == "-h") {
            options.help = true;
            continue;
        }
        if (flag == "--validation") {
            options.validation = true;
            continue;
        }
        if (flag == "--separate-passes") {
            options.separatePasses = true;
            continue;
        }
        std::string value;
        bool hasValue = false;
        if (const size_t equals = flag.find('='); flag.starts_with("--") && equals != flag.npos) {
            value = flag.substr(equals + 1);
            flag.resize(equals);
            hasValue = true;
        }
        const auto setter = valueFlags().find(flag);
        if (setter == valueFlags().end())
            fail(flag, "unknown flag (see --help)");
        if (!hasValue) {
            if (i + 1 >= args.size())
                fail(flag, "needs a value");
            value = args[++i];
        }
        setter->second(options, flag, value);
    }
    // The bake's coarsest level must stay at least 8 px: fewer levels for small TAMs.
    while (options.tam.levels > 1 && (options.tam.size >> (options.tam.levels - 1)) < 8)
        --options.tam.levels;
    return options;
}

std::string usage() {
    return "usage: hatch-engine-integration [options]\n"
           "\n"
           "A stand-in host engine: it creates its own Vulkan instance, device, queue and\n"
           "frame images, begins one rendering pass, draws a gradient and a red wall in front\n"
           "of the mesh, lets hatch::Renderer record a hatched mesh into the same pass, then\n"
           "draws a yellow panel behind the mesh (two frames in flight), copies the frame back\n"
           "and writes the last frame as a PNG.\n"
           "\n"
           "  --output FILE      PNG of the last frame (default engine_integration.png)\n"
           "  --width N          frame width, 16…4096 (default 320)\n"
           "  --height N         frame height, 16…4096 (default 240)\n"
           "  --frames N         frames to render, 1…1000 (default 4)\n"
           "  --format F         colour format: auto (rgba16f where supported), rgba16f, bgra8\n"
           "  --device D         auto (first GPU, else CPU), cpu (lavapipe), gpu\n"
           "  --mesh M           torus (default) or knot\n"
           "  --tam FILE.ktx2    a TAM written by hatch-bake (default: bake a small one)\n"
           "  --tam-tones N      tones of the baked TAM, 1…64 (default 6)\n"
           "  --tam-size N       finest size of the baked TAM, a power of two (default 128)\n"
           "  --separate-passes  the gradient alone in the host's pass, then hatch in a pass\n"
           "                     of its own (Renderer::draw instead of recordInPass)\n"
           "  --validation       VK_LAYER_KHRONOS_validation with synchronization checks;\n"
           "                     any warning or error makes the run fail (exit code 1)\n"
           "  --help             this text\n"
           "\n"
           "Exit codes: 0 success, 1 runtime failure or validation messages, 2 bad arguments.\n";
}

} // namespace host
