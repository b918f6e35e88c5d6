#version 450 core
// The fill pass (and the line passes' depth-only pre-pass): the mesh's own triangles. The shading
// quantities are computed per vertex and interpolated linearly, exactly as the shadow stroke's
// extraction interpolates them along the edges (see surface_functions.glsl), so the black
// region ends where the stroke lies.

layout(location = 0) in vec3 a_position;  // world space (the model matrix is the identity)
layout(location = 1) in vec3 a_normal;

layout(location = 0) uniform mat4 u_view_projection;
layout(location = 8) uniform vec3 u_light_world;  // unit, toward the light
layout(location = 9) uniform float u_alpha;

#include "surface_functions.glsl"

out float v_intensity;  // n.l
out float v_ragged;     // the terminator's noise offset (0 when --ragged is off)

void main() {
    gl_Position = u_view_projection * vec4(a_position, 1.0);
    v_intensity = dot(a_normal, u_light_world);
    v_ragged = ragged_offset(a_position);
}
