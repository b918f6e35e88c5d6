#version 450 core
// Brown's thresholded shading: i = n.l; black below the cutoff alpha, else the narrow gradient
// ((i / 2)^2 + 0.75) * white, from 0.75 at i = 0 to 1 at i = 1. Per fragment, so the line
// between light and shadow follows the interpolated normal, not the triangle edges.

in vec3 v_normal_camera;

layout(location = 8) uniform vec3 u_light_camera;  // unit, toward the light
layout(location = 9) uniform float u_alpha;
layout(location = 10) uniform int u_soft_edges;  // multisampling: blend across the shadow line

layout(location = 0) out vec4 out_color;

void main() {
    vec3 n = normalize(v_normal_camera);
    if (!gl_FrontFacing) n = -n;  // the inside of an open mesh is lit as its other side
    float i = dot(n, u_light_camera);
    float half_i = 0.5 * i;
    float lit = half_i * half_i + 0.75;
    float shade = i < u_alpha ? 0.0 : lit;
    // About one pixel of blend, so the shadow line is as smooth as the multisampled edges.
    if (u_soft_edges != 0) shade = lit * clamp((i - u_alpha) / max(fwidth(i), 1e-6) + 0.5, 0.0, 1.0);
    out_color = vec4(vec3(shade), 1.0);
}
