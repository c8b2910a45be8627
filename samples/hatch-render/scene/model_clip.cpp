// resolveClip: by index or by name, with the model's clip names in the message.
#include "model_clip.hpp"

namespace hatch::render_cli {

namespace {

/// "'walk', 'run'" (at most the first 10, then "...").
std::string clipNames(const assets::Skeleton& skeleton) {
    constexpr size_t kMaxListed = 10;
    std::string names;
    for (size_t i = 0; i < skeleton.animations.size() && i <= kMaxListed; ++i) {
        if (!names.empty())
            names.append(", ");
        names.append(i < kMaxListed ? quoted(skeleton.animations[i].name) : std::string("..."));
    }
    return names;
}

} // namespace

std::variant<size_t, RenderFailure>
resolveClip(const ClipChoice& choice, const assets::Skeleton& skeleton, const SceneObject& object) {
    std::string where = choice.origin + ": ";
    if (choice.origin.starts_with("--")) // the flag applies to every model: say which
        where.append(object.origin).append(": ");
    where.append(object.modelPath);
    const size_t count = skeleton.animations.size();
    if (count == 0)
        return badInput(where + " has no animations");
    if (const auto* index = std::get_if<uint32_t>(&choice.clip)) {
        if (*index < count)
            return size_t(*index);
        return badInput(where + " has no animation " + std::to_string(*index) + "; it has " +
                        std::to_string(count) + " (0.." + std::to_string(count - 1) +
                        "): " + clipNames(skeleton));
    }
    const std::string& name = std::get<std::string>(choice.clip);
    for (size_t i = 0; i < count; ++i)
        if (skeleton.animations[i].name == name)
            return i;
    return badInput(where + " has no animation named " + quoted(name) + "; it has " +
                    clipNames(skeleton));
}

} // namespace hatch::render_cli
