// Alpha cutouts for the passes beside the shading one (the outline hull, the depth prepass):
// the item's surface texture (set 2, the same binding as the hatching fragment shader's) on
// the mesh's UVs, and the material's cutoff (MaterialRecord::modes.w), as hatch_fragment.glsl
// tests them, so every pass cuts the same fragments away.
layout(set = 2, binding = 0) uniform sampler2D surfaceTexture;

bool cutAway(vec2 uv) {
    return texture(surfaceTexture, uv).a < uintBitsToFloat(itemMaterial().modes.w);
}
