#version 450 core
// Fins by geometry shader: one point per edge, its EVO read as vertex attributes straight from
// the file's section; fin_geometry.geom decides and emits the quad.

layout(location = 0) in vec3 a_v0;
layout(location = 1) in vec3 a_v1;
layout(location = 2) in vec3 a_v2;
layout(location = 3) in vec3 a_v3;
layout(location = 4) in vec3 a_n0;
layout(location = 5) in vec3 a_n1;

out EvoVertex {
    vec3 v0, v1, v2, v3, n0, n1;
    flat uint edge;
} evo_out;

void main() {
    evo_out.v0 = a_v0;
    evo_out.v1 = a_v1;
    evo_out.v2 = a_v2;
    evo_out.v3 = a_v3;
    evo_out.n0 = a_n0;
    evo_out.n1 = a_n1;
    evo_out.edge = uint(gl_VertexID);  // one point per edge
    gl_Position = vec4(0.0);
}
