#version 450 core
// The per-vertex function whose zero set the surface strokes follow (surface_functions.glsl),
// once per vertex per frame, for contour_extract.comp to read: each vertex is shared by about
// six triangles, and one value per vertex also means every triangle sees the same bits.

layout(local_size_x = 64) in;

#include "frame_block.glsl"
#include "contour_block.glsl"

#include "surface_functions.glsl"

layout(std430, binding = 0) readonly buffer VertexBuffer {
    float vertex_floats[];  // 6 per vertex: position, normal (the file's VERT section)
};
layout(std430, binding = 4) writeonly buffer ValueBuffer {
    float vertex_values[];
};

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint v = gl_GlobalInvocationID.x; v < contour.vertex_count; v += stride) {
        vec3 p = vec3(vertex_floats[6 * v], vertex_floats[6 * v + 1], vertex_floats[6 * v + 2]);
        vec3 n = vec3(vertex_floats[6 * v + 3], vertex_floats[6 * v + 4], vertex_floats[6 * v + 5]);
        float value;
        if (contour.kind == 0) {
            value = shadow_function(dot(n, frame.light_world), p, frame.alpha);
        } else {
            vec3 to_viewer = frame.ortho != 0 ? frame.toward_viewer : normalize(frame.eye - p);
            value = dot(n, to_viewer);
        }
        vertex_values[v] = value;
    }
}
