// Linear blend skinning for the vertex shaders. A skinned variant defines SKINNED before
// including this: its vertices carry four joints and weights (binding 1), and the frame's
// joint palette holds each joint's matrix from the bind pose to this frame's object space;
// the item's palette starts at joint draw.normalMatrix[1].w. Without SKINNED, posed() and
// posedNormal() return the vertex as it is.
#ifdef SKINNED
layout(std430, set = 0, binding = 2) readonly buffer Joints {
    mat4 joints[];
} palette;

layout(location = 3) in uvec4 inJoints;
layout(location = 4) in vec4 inWeights;

// `precise` throughout, so the depth prepass and the shading pass pose a vertex identically.
mat4 jointBlend() {
    uint base = uint(draw.normalMatrix[1].w);
    precise mat4 m = inWeights.x * palette.joints[base + inJoints.x] +
                     inWeights.y * palette.joints[base + inJoints.y] +
                     inWeights.z * palette.joints[base + inJoints.z] +
                     inWeights.w * palette.joints[base + inJoints.w];
    return m;
}

// A bind-pose position in this frame's object space.
vec4 posed(vec3 p) {
    precise vec4 q = jointBlend() * vec4(p, 1.0);
    return q;
}

// A bind-pose normal in this frame's object space (unnormalised; the joints are rigid or
// uniformly scaled).
vec3 posedNormal(vec3 n) {
    return mat3(jointBlend()) * n;
}
#else
vec4 posed(vec3 p) {
    return vec4(p, 1.0);
}

vec3 posedNormal(vec3 n) {
    return n;
}
#endif
