#version 450 core
// The chained strokes (runtime/stroke_chains.h): each drawn node's segment as one screen quad,
// six vertices per segment from gl_VertexID, drawn with the extraction's own indirect count.
// The quad is generous (the join's reach and the cap past both ends); chain_stroke.frag cuts it
// exactly: the band of the local width, ended at a joint by the line that halves the turn, which
// both neighbours compute from the same two directions, so the strip has no notch and no pixel
// inked twice; at a chain's open ends a round cap or the brush's point.

#include "frame_block.glsl"
#include "chain_block.glsl"
#include "chain_structs.glsl"

layout(std430, binding = 3) readonly buffer Nodes {
    ChainNode nodes[];
};
layout(std430, binding = 9) readonly buffer Strokes {
    StrokeRecord strokes[];
};

flat out vec4 v_ends;        // start, end (window pixels)
flat out vec4 v_param;       // s at start, s at end, chain length, arc at start
flat out vec4 v_joins;       // xy: the start join's tangent (0: an open end), zw: the end's
flat out vec2 v_depths;      // the ends' window depths (for a partly hidden segment)
flat out uint v_flags;
flat out float v_period;
flat out vec2 v_direction;   // the node's direction (direction_of)

const int kCornerOfVertex[6] = int[6](3, 0, 2, 2, 0, 1);

const float kShortNode = 0.5;  // pixels: shorter nodes take their direction from their neighbours

// A node's direction on the screen, as it and both its neighbours use it (for its band and for
// the joins): its own, or for a node too short to have a meaningful one (a crossing near a
// vertex) the chord from its predecessor's start to its successor's end.
vec2 direction_of(uint n) {
    StrokeRecord r = strokes[n];
    vec2 d = r.ends.zw - r.ends.xy;
    float len = length(d);
    if (len < kShortNode) {
        vec2 from = r.info.z != kNone && (strokes[r.info.z].info.x & kDrawn) != 0u ? strokes[r.info.z].ends.xy : r.ends.xy;
        vec2 to = r.info.w != kNone && (strokes[r.info.w].info.x & kDrawn) != 0u ? strokes[r.info.w].ends.zw : r.ends.zw;
        d = to - from;
        len = length(d);
    }
    return len > 0.0 ? d / len : vec2(1.0, 0.0);
}

// The line halving the turn between two directions, as a unit tangent; 0 where there is no
// usable join (no neighbour, or the line doubles back on itself).
vec2 join_tangent(vec2 d_in, vec2 d_out) {
    precise vec2 t = d_in + d_out;
    float len = length(t);
    return len > 1e-3 ? t / len : vec2(0.0);
}

void main() {
    // The indirect count is the extraction's, which counts segments a full buffer did not store.
    uint segment = min(uint(gl_VertexID / 6), max(chain.capacity, 1u) - 1u);
    uint n = 2u * segment;
    if ((strokes[n].info.x & kCanonical) == 0u) n += 1u;
    StrokeRecord r = strokes[n];
    v_flags = r.info.x;
    if (uint(gl_VertexID / 6) >= chain.capacity || (r.info.x & kDrawn) == 0u ||
        (r.info.x & (kSeenStart | kSeenEnd)) == 0u) {
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);  // outside the clip volume: nothing drawn
        v_ends = vec4(0.0);
        v_param = vec4(0.0);
        v_joins = vec4(0.0);
        v_depths = vec2(0.0);
        v_period = 1.0;
        v_direction = vec2(1.0, 0.0);
        return;
    }
    vec2 d = direction_of(n);
    vec2 t0 = vec2(0.0), t1 = vec2(0.0);
    if (r.info.z != kNone && (strokes[r.info.z].info.x & kDrawn) != 0u) t0 = join_tangent(direction_of(r.info.z), d);
    if (r.info.w != kNone && (strokes[r.info.w].info.x & kDrawn) != 0u) t1 = join_tangent(d, direction_of(r.info.w));
    v_direction = d;
    v_ends = r.ends;
    v_param = r.param;
    v_joins = vec4(t0, t1);
    v_depths = nodes[n].rank.zw;
    v_period = r.brush.w;

    int corner = kCornerOfVertex[gl_VertexID % 6];
    bool at_end = corner == 1 || corner == 2;
    float side = corner < 2 ? 1.0 : -1.0;
    vec2 along = d;
    vec2 across = vec2(-along.y, along.x);
    // As tight as the ink: past an end by the cap (an open end) or by what the mitre reaches
    // beyond the end along the node (half width times the tangent of half the turn, at most the
    // bevel), across by the half width; a pixel more for the edge's coverage.
    vec2 t = at_end ? t1 : t0;
    float reach_along = chain.half_width + 1.0;
    if (t != vec2(0.0)) {
        float c = abs(dot(t, along));
        float tangent = c > 1e-3 ? sqrt(max(1.0 - c * c, 0.0)) / c : kBevelHalfWidths;
        reach_along = min(tangent, kBevelHalfWidths) * chain.half_width + 1.0;
    }
    float reach_across = chain.half_width + 1.0;
    vec2 px = (at_end ? r.ends.zw + reach_along * along : r.ends.xy - reach_along * along) + side * reach_across * across;
    vec2 ndc = (px - chain.viewport_origin) / frame.viewport * 2.0 - 1.0;
    gl_Position = vec4(ndc, 0.0, 1.0);
}
