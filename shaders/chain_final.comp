#version 450 core
// Each drawn node's stroke record: s at its ends (its chain's offset plus or minus its arc
// length, in pixels), whether each end is seen, and the texture period. The offset is the last
// frame's offset moved by the agreed votes' change, rounded to 1/256 px, so a still picture
// keeps its s bit for bit while a moving one follows its strokes. A closed chain's s wraps into
// the window its last frame had, so the loop's seam stays where it was on the paper, and its
// texture period divides its length, so the seam shows no jump in the texture.
layout(local_size_x = 64) in;

#include "chain_common.glsl"
#include "chain_history.glsl"

layout(std430, binding = 3) readonly buffer Nodes {
    ChainNode nodes[];
};
layout(std430, binding = 6) readonly buffer Heads {
    ChainHead heads[];
};
layout(std430, binding = 7) readonly buffer Votes {
    ChainVote votes[];
};
layout(std430, binding = 9) writeonly buffer Strokes {
    StrokeRecord strokes[];
};
layout(binding = 0) uniform sampler2D u_depth;  // the frame's depth so far (a copy)

const float kSnap = 256.0;  // the offset moves in steps of 1/256 px

// Whether a point at window depth `depth` is in front of what the depth buffer holds round it:
// the farthest depth of the 3x3 pixels is taken, so a point on the silhouette (half the pixels
// background) is seen, and a point behind an occluder (all nine nearer) is not.
bool seen(vec2 window_px, float depth) {
    if (chain.has_depth == 0) return true;
    ivec2 size = textureSize(u_depth, 0);
    ivec2 centre = ivec2(floor(window_px - chain.viewport_origin));
    float farthest = 0.0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            farthest = max(farthest, texelFetch(u_depth, clamp(centre + ivec2(dx, dy), ivec2(0), size - 1), 0).r);
    return depth <= farthest + chain.depth_tolerance;
}

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
        ChainNode node = nodes[n];
        uint flags = node.link.z;
        if ((flags & kDrawn) == 0u) {
            strokes[n] = StrokeRecord(vec4(0.0), vec4(0.0), vec4(0.0), uvec4(flags, node.link.w, kNone, kNone));
            continue;
        }
        uint head = node.link.w;
        float length_px = uintBitsToFloat(heads[head].sums.x);
        bool closed = (flags & kClosed) != 0u;
        float direction = 1.0, offset = 0.0, window = 0.0;
        bool carried_window = false;
        uint representative = heads[head].sums.w;
        if (representative != kNone && heads[head].trim.y > 0) {
            ChainVote r = votes[representative & 0xffffffu];
            StrokeRecord before = previous[floatBitsToUint(r.vote.w)];
            direction = r.vote.y;
            float agreed = r.vote.x + float(heads[head].trim.x) / (1024.0 * float(heads[head].trim.y));
            float change = agreed - before.brush.x;
            if (closed && length_px > 0.0) change -= length_px * round(change / length_px);
            offset = before.brush.x + round(change * kSnap) / kSnap;
            window = before.brush.z;
            carried_window = (before.info.x & kClosed) != 0u;
        }
        if (closed && !carried_window) window = direction > 0.0 ? offset : offset - length_px;
        float s_start = offset + direction * node.rank.y;
        if (closed && length_px > 0.0) s_start = window + mod(s_start - window, length_px);
        float s_end = s_start + direction * node.rank.x;
        float period = chain.stroke_period;
        if (closed) period = length_px / max(1.0, round(length_px / chain.stroke_period));
        if (seen(node.ends.xy, node.rank.z)) flags |= kSeenStart;
        if (seen(node.ends.zw, node.rank.w)) flags |= kSeenEnd;
        strokes[n] = StrokeRecord(node.ends, vec4(s_start, s_end, length_px, node.rank.y),
                                  vec4(offset, direction, window, period), uvec4(flags, head, node.link.x, node.link.y));
    }
}
