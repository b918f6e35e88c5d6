#version 450 core
// The per-vertex function whose zero set the surface strokes follow (surface_functions.glsl),
// once per vertex per frame, for contour_extract.comp to read: each vertex is shared by about
// six triangles, and one value per vertex also means every triangle sees the same bits.

layout(local_size_x = 64) in;

layout(location = 0) uniform int u_kind;            // 0 shadow, 1 silhouette
layout(location = 1) uniform vec3 u_light_world;    // shadow: unit, toward the light
layout(location = 2) uniform float u_alpha;
layout(location = 3) uniform vec3 u_eye;            // silhouette, perspective
layout(location = 4) uniform vec3 u_toward_viewer;  // silhouette, ortho
layout(location = 5) uniform int u_ortho;
layout(location = 6) uniform uint u_vertex_count;

#include "surface_functions.glsl"

layout(std430, binding = 0) readonly buffer VertexBuffer {
    float vertex_floats[];  // 6 per vertex: position, normal (the file's VERT section)
};
layout(std430, binding = 4) writeonly buffer ValueBuffer {
    float vertex_values[];
};

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint v = gl_GlobalInvocationID.x; v < u_vertex_count; v += stride) {
        vec3 p = vec3(vertex_floats[6 * v], vertex_floats[6 * v + 1], vertex_floats[6 * v + 2]);
        vec3 n = vec3(vertex_floats[6 * v + 3], vertex_floats[6 * v + 4], vertex_floats[6 * v + 5]);
        float value;
        if (u_kind == 0) {
            value = shadow_function(dot(n, u_light_world), p, u_alpha);
        } else {
            vec3 to_viewer = u_ortho != 0 ? u_toward_viewer : normalize(u_eye - p);
            value = dot(n, to_viewer);
        }
        vertex_values[v] = value;
    }
}
