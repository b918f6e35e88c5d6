#version 450 core
// Fins by vertex pulling: the EVO section as it is in the file (one per edge), read from a
// storage buffer; the edge and the corner are found from gl_VertexID alone (4 per edge). Drawn
// in batches: each binds its range of the EVO section and draws one small shared index pattern
// (see pass_outline.cpp), so the vertex cache shades each corner once, not once per triangle,
// and no storage-block size limit applies to the whole section.

#include "fin_common.glsl"

layout(std430, binding = 0) readonly buffer EvoBuffer {
    float evo_floats[];  // 18 per edge: v0, v1, v2, v3, n0, n1 (vec3 would be padded to 16 bytes)
};

noperspective out vec2 v_stroke_px;
flat out float v_length_px;
flat out vec2 v_u_frame;

vec3 evo_vec3(int edge, int field) {
    int base = edge * 18 + field * 3;
    return vec3(evo_floats[base], evo_floats[base + 1], evo_floats[base + 2]);
}

void main() {
    int edge = gl_VertexID / 4;
    Evo e = fins.evo_from_edges == 1u ? evo_from_edges(fins.first_edge + uint(edge))
                                      : Evo(evo_vec3(edge, 0), evo_vec3(edge, 1), evo_vec3(edge, 2), evo_vec3(edge, 3),
                                            evo_vec3(edge, 4), evo_vec3(edge, 5));
    FinVertex fin;
    if (fin_is_drawn(e, fins.first_edge + uint(edge))) {
        fin = fin_vertex(e, gl_VertexID % 4);
    } else {
        fin = FinVertex(kNotDrawn, vec2(0.0), 0.0, vec2(0.0));
    }
    gl_Position = fin.clip;
    v_stroke_px = fin.stroke_px;
    v_length_px = fin.length_px;
    v_u_frame = fin.u_frame;
}
