#version 450 core
// Emits the fin of one edge as a four-vertex strip, or nothing when it is not drawn. The strip
// order 3, 0, 2, 1 splits the quad along the same diagonal (corner 0 to corner 2) as the other
// two modes' triangles.

#include "fin_common.glsl"

layout(points) in;
layout(triangle_strip, max_vertices = 4) out;

in EvoVertex {
    vec3 v0, v1, v2, v3, n0, n1;
    flat uint edge;
} evo_in[];

noperspective out vec2 v_stroke_px;
flat out float v_length_px;
flat out vec2 v_u_frame;

void main() {
    Evo e = fins.evo_from_edges == 1u ? evo_from_edges(evo_in[0].edge)
                                      : Evo(evo_in[0].v0, evo_in[0].v1, evo_in[0].v2, evo_in[0].v3, evo_in[0].n0, evo_in[0].n1);
    if (!fin_is_drawn(e, evo_in[0].edge)) return;
    const int kStripCorners[4] = int[4](3, 0, 2, 1);
    for (int i = 0; i < 4; ++i) {
        FinVertex fin = fin_vertex(e, kStripCorners[i]);
        gl_Position = fin.clip;
        v_stroke_px = fin.stroke_px;
        v_length_px = fin.length_px;
        v_u_frame = fin.u_frame;
        EmitVertex();
    }
    EndPrimitive();
}
