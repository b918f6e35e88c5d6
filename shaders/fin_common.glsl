// The outline fin of one edge, shared by the three fin modes (included by fin_paper.vert,
// fin_pulled.vert and fin_geometry.geom), so that they compute the same corners bit for bit.
// Whether an edge is drawn is fin_rule.glsl's fin_is_drawn (the outline's segments ask it too).
//
// Brown's fin: in screen space
// p = normalize(s0.y - s1.y, s1.x - s0.x) and the corners s0 + p, s1 + p, s1 - p, s0 - p; here
// s is in pixels (after the perspective divide), p is scaled to half the line width, and the
// quad is also extended by half the width past both ends, where fin.frag rounds it off, so
// neighbouring fins overlap at their joints instead of leaving notches.

#include "fin_rule.glsl"
#include "evo_from_edges.glsl"

struct FinVertex {
    vec4 clip;
    vec2 stroke_px;  // along the edge from s0, across it from its center line; pixels
    float length_px; // |s1 - s0|
    vec2 u_frame;    // stroke u (pixels) at s0 and the sign that makes u run the same way on every edge
};

// Where fins that are not drawn go: past the far plane, all four corners on one point, so
// the rasterizer drops them without a fragment.
const vec4 kNotDrawn = vec4(0.0, 0.0, 2.0, 1.0);

// corner 0: s0 + p, 1: s1 + p, 2: s1 - p, 3: s0 - p (Brown's order).
FinVertex fin_vertex(Evo e, int corner) {
    FinVertex fin;
    vec4 c0 = frame.view_projection * vec4(e.v0, 1.0);
    vec4 c1 = frame.view_projection * vec4(e.v1, 1.0);
    if (behind_eye(c0, c1)) {
        fin.clip = kNotDrawn;
        fin.stroke_px = vec2(0.0);
        fin.length_px = 0.0;
        fin.u_frame = vec2(0.0);
        return fin;
    }
    vec2 half_viewport = 0.5 * frame.viewport;
    vec2 s0 = c0.xy / c0.w * half_viewport;
    vec2 s1 = c1.xy / c1.w * half_viewport;
    vec2 d = s1 - s0;
    float len = length(d);
    vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 p = vec2(-dir.y, dir.x);

    bool at_end1 = corner == 1 || corner == 2;
    float side = corner < 2 ? 1.0 : -1.0;
    vec4 c = at_end1 ? c1 : c0;
    vec2 offset_px = fins.half_width * (side * p + (at_end1 ? dir : -dir));
    fin.clip = c + vec4(offset_px / half_viewport * c.w, 0.0, 0.0);
    fin.clip.z -= fins.depth_bias * fin.clip.w;
    fin.stroke_px = vec2(at_end1 ? len + fins.half_width : -fins.half_width, side * fins.half_width);
    fin.length_px = len;
    // u follows a fixed screen direction family: edges that continue each other (whichever way
    // their vertices run) get nearly continuous texture coordinates.
    float flip = (dir.x > 0.0 || (dir.x == 0.0 && dir.y > 0.0)) ? 1.0 : -1.0;
    fin.u_frame = vec2(flip * dot(s0, dir), flip);
    return fin;
}
