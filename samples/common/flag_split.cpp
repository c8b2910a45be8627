// splitFlags.
#include "hatch/samples/flag_split.hpp"

namespace hatch::samples {

std::variant<std::vector<FlagValue>, Failure> splitFlags(std::span<const std::string_view> args,
                                                         const TakesValue& takesValue) {
    std::vector<FlagValue> flags;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string_view arg = args[i];
        if (arg.size() < 3 || !arg.starts_with("--"))
            return badInput("unexpected argument " + quoted(arg) + " (flags start with --)");
        const size_t equals = arg.find('=');
        const std::string name(
            arg.substr(2, equals == std::string_view::npos ? arg.npos : equals - 2));
        const std::optional<bool> needsValue = takesValue(name);
        if (!needsValue)
            return badInput("unknown flag " + quoted("--" + name) + " (see --help)");
        if (!*needsValue) {
            if (equals != std::string_view::npos)
                return badInput("--" + name + " takes no value");
            if (name == "help" || name == "version")
                return std::vector<FlagValue>{{name, {}}};
            flags.push_back({name, {}});
            continue;
        }
        if (equals != std::string_view::npos) {
            flags.push_back({name, std::string(arg.substr(equals + 1))});
            continue;
        }
        if (i + 1 >= args.size() || args[i + 1].starts_with("--"))
            return badInput("missing value for --" + name);
        flags.push_back({name, std::string(args[++i])});
    }
    return flags;
}

MetaCommand metaCommand(std::span<const FlagValue> flags) {
    if (flags.size() != 1)
        return MetaCommand::None;
    if (flags[0].name == "help")
        return MetaCommand::Help;
    return flags[0].name == "version" ? MetaCommand::Version : MetaCommand::None;
}

} // namespace hatch::samples
