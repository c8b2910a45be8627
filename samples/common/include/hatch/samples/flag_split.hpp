// splitFlags: the arguments after the program name as (name, value) pairs.
#pragma once

#include "hatch/samples/failure.hpp"

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hatch::samples {

struct FlagValue {
    std::string name;  ///< without "--"
    std::string value; ///< empty for a switch
};

/// nullopt: not a flag of the program; true: takes a value; false: a switch.
using TakesValue = std::function<std::optional<bool>(std::string_view name)>;

/// Splits the arguments into flags, each as '--flag VALUE' or '--flag=VALUE' (a switch takes
/// no value). Stops early (and returns just that flag) at --help or --version, so those work
/// even after a mistake later on the line.
std::variant<std::vector<FlagValue>, Failure> splitFlags(std::span<const std::string_view> args,
                                                         const TakesValue& takesValue);

/// What the command line asks for besides the program's own job.
enum class MetaCommand { None, Help, Version };

/// Help or Version when the split flags are exactly --help or --version (splitFlags stops at
/// them), else None.
MetaCommand metaCommand(std::span<const FlagValue> flags);

/// The skeleton both command lines share: split the arguments, and answer --help or --version
/// (parsed.command = help or version) before any flag is applied; else apply each flag with
/// `apply` (a failure stops) and check the whole with `finish`.
template <class Parsed, class Command, class Apply, class Finish>
std::variant<Parsed, Failure> parseCommandLineWith(std::span<const std::string_view> args,
                                                   const TakesValue& takesValue, Command help,
                                                   Command version, Apply apply, Finish finish) {
    auto split = splitFlags(args, takesValue);
    if (auto* failure = std::get_if<Failure>(&split))
        return *failure;
    const auto& flags = std::get<std::vector<FlagValue>>(split);
    Parsed parsed;
    if (const MetaCommand meta = metaCommand(flags); meta != MetaCommand::None) {
        parsed.command = meta == MetaCommand::Help ? help : version;
        return parsed;
    }
    if (std::optional<Failure> failure = apply(flags, parsed.options))
        return *failure;
    if (std::optional<Failure> failure = finish(parsed.options))
        return *failure;
    return parsed;
}

} // namespace hatch::samples
