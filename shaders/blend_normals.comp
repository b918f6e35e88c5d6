#version 450 core
// The drawn vertices with their normals blended for --simplify (simplify.glsl): positions copied,
// normals rewritten, from the file's vertices into the buffer every pass reads. Runs when the
// amount changes, not every frame.

layout(local_size_x = 64) in;

#include "blend_block.glsl"

layout(std430, binding = 0) readonly buffer SourceVertices {
    float source_floats[];  // 6 per vertex: position, normal (the file's VERT or RVTX)
};
layout(std430, binding = 1) writeonly buffer DrawnVertices {
    float drawn_floats[];
};
layout(std430, binding = 2) readonly buffer SmoothedNormals {
    uint smoothed_words[];  // SNRM: blend.simplify_levels levels of blend.vertex_count words
};

#include "simplify.glsl"

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint v = gl_GlobalInvocationID.x; v < blend.vertex_count; v += stride) {
        vec3 own = vec3(source_floats[6 * v + 3], source_floats[6 * v + 4], source_floats[6 * v + 5]);
        vec3 n = simplified_normal(own, v, blend.vertex_count, blend.simplify, blend.simplify_levels);
        for (uint k = 0u; k < 3u; ++k) drawn_floats[6 * v + k] = source_floats[6 * v + k];
        drawn_floats[6 * v + 3] = n.x;
        drawn_floats[6 * v + 4] = n.y;
        drawn_floats[6 * v + 5] = n.z;
    }
}
