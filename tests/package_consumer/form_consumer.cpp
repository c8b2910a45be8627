// A program against the installed package's hatch::form (and, through it, Eigen3): the cross
// field of a tiny sphere, each direction a unit tangent at its vertex.
#include <hatch/form/direction_field.hpp>
#include <hatch/mesh.hpp>

#include <cmath>
#include <cstdio>

int main() {
    const hatch::MeshData sphere = hatch::makeSphere(12, 6);
    auto field = hatch::form::computeDirectionField(sphere);
    if (!field || field->directions.size() != sphere.vertices.size()) {
        std::printf("form consumer: FAILED (%s)\n",
                    field ? "wrong direction count" : field.error().message.c_str());
        return 1;
    }
    for (size_t i = 0; i < sphere.vertices.size(); ++i) {
        const auto& d = field->directions[i];
        const float* n = sphere.vertices[i].normal;
        const float length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const float normalPart = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
        if (std::fabs(length - 1.0f) > 1e-3f || std::fabs(normalPart) > 1e-2f) {
            std::printf("form consumer: FAILED (vertex %zu: length %g, normal part %g)\n", i,
                        double(length), double(normalPart));
            return 1;
        }
    }
    std::printf("form consumer: a cross field over %zu vertices\n", field->directions.size());
    return 0;
}
