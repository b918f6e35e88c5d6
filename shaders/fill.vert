#version 450 core
// The fill pass (and the outline's depth-only pre-pass): the mesh's own triangles.

layout(location = 0) in vec3 a_position;  // world space (the model matrix is the identity)
layout(location = 1) in vec3 a_normal;

layout(location = 0) uniform mat4 u_view_projection;
layout(location = 4) uniform mat3 u_world_to_camera;

out vec3 v_normal_camera;

void main() {
    gl_Position = u_view_projection * vec4(a_position, 1.0);
    v_normal_camera = u_world_to_camera * a_normal;
}
