#include "object_materials.hpp"

#include "render_flags.hpp"

#include <algorithm>

namespace hatch::render_cli {

namespace {

/// Applies one of an object's shading keys to `options.shading.material`.
Result<void> applyShadingKey(const std::string& name, const std::string& value,
                             RenderOptions& options) {
    for (const ShadingSwitch& shadingSwitch : shadingSwitches())
        if (shadingSwitch.name == name) {
            const bool on = value == "true";
            options.shading.material.*shadingSwitch.field = shadingSwitch.inverted ? !on : on;
            return {};
        }
    const RenderFlag* flag = findFlag(name);
    if (!flag)
        return makeError("unknown shading key '" + name + "'");
    return flag->apply(value, options);
}

} // namespace

std::variant<std::vector<Material>, RenderFailure>
objectMaterials(const RenderOptions& options, TamId defaultTam,
                const std::vector<TamId>& namedTams) {
    std::vector<Material> materials;
    const size_t objects = std::max<size_t>(options.objects.size(), 1);
    for (size_t i = 0; i < objects; ++i) {
        RenderOptions scratch; // the scene's material, then the object's keys over it
        scratch.shading.material = options.shading.material;
        scratch.shading.material.tam = defaultTam;
        if (i < options.objects.size()) {
            const SceneObject& object = options.objects[i];
            for (const auto& [name, value] : object.shading)
                if (auto applied = applyShadingKey(name, value, scratch); !applied)
                    return badInput(object.origin + ".shading." + name + ": " +
                                    applied.error().message);
            if (!object.tam.empty()) {
                const auto named =
                    std::find_if(options.tams.begin(), options.tams.end(),
                                 [&](const NamedTam& t) { return t.name == object.tam; });
                if (named == options.tams.end())
                    return badInput(object.origin + ".tam: no TAM named " + quoted(object.tam));
                scratch.shading.material.tam = namedTams[size_t(named - options.tams.begin())];
            }
        }
        materials.push_back(scratch.shading.material);
    }
    return materials;
}

} // namespace hatch::render_cli
