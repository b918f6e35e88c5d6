#version 450 core
// Fins, the paper's layout: every EVO stored four times, each copy with its corner index
// (built on the GPU by paper_expand.comp), drawn as two indexed triangles per edge.

#include "fin_common.glsl"

layout(location = 0) in vec3 a_v0;
layout(location = 1) in vec3 a_v1;
layout(location = 2) in vec3 a_v2;
layout(location = 3) in vec3 a_v3;
layout(location = 4) in vec3 a_n0;
layout(location = 5) in vec3 a_n1;
layout(location = 6) in float a_corner;

noperspective out vec2 v_stroke_px;
flat out float v_length_px;
flat out vec2 v_u_frame;

void main() {
    Evo e = Evo(a_v0, a_v1, a_v2, a_v3, a_n0, a_n1);
    FinVertex fin;
    if (fin_is_drawn(e, uint(gl_VertexID) / 4u)) {  // 4 corners per edge, indices over all edges
        fin = fin_vertex(e, int(a_corner));
    } else {
        fin = FinVertex(kNotDrawn, vec2(0.0), 0.0, vec2(0.0));
    }
    gl_Position = fin.clip;
    v_stroke_px = fin.stroke_px;
    v_length_px = fin.length_px;
    v_u_frame = fin.u_frame;
}
