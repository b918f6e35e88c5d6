#version 450 core
// The hatch pass: the mesh's triangles again, over the fill, with the baked direction field
// (FELD) as a vertex attribute. The field is defined up to sign, so it is interpolated as the
// tensor t t^T of the stripes' across direction t = n x d, which is the same for d and -d:
// blending t itself would cancel between vertices whose signs disagree.

layout(location = 0) in vec3 a_position;   // world space (the model matrix is the identity)
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_direction;  // FELD direction: unit, tangent

#include "frame_block.glsl"

#include "surface_functions.glsl"

out vec3 v_position;
out vec3 v_normal;
out vec3 v_tensor_diagonal;  // t t^T: xx, yy, zz
out vec3 v_tensor_off;       // xy, xz, yz
out float v_intensity;       // n.l, as the fill's
out float v_ragged;

void main() {
    gl_Position = frame.view_projection * vec4(a_position, 1.0);
    vec3 t = cross(a_normal, a_direction);
    v_position = a_position;
    v_normal = a_normal;
    v_tensor_diagonal = t * t;
    v_tensor_off = vec3(t.x * t.y, t.x * t.z, t.y * t.z);
    v_intensity = dot(a_normal, frame.light_world);
    v_ragged = ragged_offset(a_position);
}
