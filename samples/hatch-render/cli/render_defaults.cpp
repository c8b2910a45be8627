// The defaults of hatch-render that differ from the library's.
#include "render_options.hpp"

#include <cmath>

namespace hatch::render_cli {

bake::TamSpec defaultRenderSpec() {
    return bake::TamSpec{}; // the default bake: 16 tones, 1000 candidates (cached, tam_cache)
}

Light defaultLight() {
    Light light;
    light.type = LightType::Directional;
    const float component = 1.0f / std::sqrt(3.0f);
    // From the upper left front towards the lower right back.
    light.direction[0] = component;
    light.direction[1] = -component;
    light.direction[2] = -component;
    return light;
}

float defaultTiling(MeshKind mesh) {
    switch (mesh) {
    case MeshKind::Sphere:
    case MeshKind::Torus:
        return 4.0f; // u runs once around the whole mesh
    case MeshKind::Model:
        return 4.0f; // commonly one UV unit over the whole model; triplanar and field: across it
    case MeshKind::Plane:
        return 2.0f; // the plane is 2 units wide
    case MeshKind::Knot:
        break; // u already runs in steps of the tube's circumference
    }
    return 1.0f;
}

} // namespace hatch::render_cli
