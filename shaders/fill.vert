#version 450 core
// The fill pass (and the line passes' depth-only pre-pass): the mesh's own triangles. The shading
// quantities are computed per vertex and interpolated linearly, exactly as the shadow stroke's
// extraction interpolates them along the edges (see surface_functions.glsl), so the black
// region ends where the stroke lies.

layout(location = 0) in vec3 a_position;  // world space (the model matrix is the identity)
layout(location = 1) in vec3 a_normal;

#include "frame_block.glsl"

#include "surface_functions.glsl"

out float v_intensity;  // n.l
out float v_ragged;     // the terminator's noise offset (0 when --ragged is off)

void main() {
    gl_Position = frame.view_projection * vec4(a_position, 1.0);
    v_intensity = dot(a_normal, frame.light_world);
    v_ragged = ragged_offset(a_position);
}
