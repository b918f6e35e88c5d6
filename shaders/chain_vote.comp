#version 450 core
// Which copy of each chain is kept, which chains are drawn (--min-stroke), and each drawn node's
// vote for where its chain's brush parameter starts: Kalnins et al. (2003) carry a stroke's
// parameterization from frame to frame by sampling the last frame's strokes; here a node looks
// for the nearest last-frame stroke pixel within 2 px of its middle, and votes for the offset
// that gives its middle the s that stroke had there, with the direction s ran in.
layout(local_size_x = 64) in;

#include "chain_common.glsl"
#include "chain_history.glsl"

layout(std430, binding = 3) buffer Nodes {
    ChainNode nodes[];
};
layout(std430, binding = 6) buffer Heads {
    ChainHead heads[];
};
layout(std430, binding = 7) writeonly buffer Votes {
    ChainVote votes[];
};

const float kMatchRadius = 2.0;  // pixels: the issue's "within 2 px"

// The key a chain copy is compared by: where an open copy starts, or, for a closed one (whose
// two copies start at the same key), where its head ends.
uvec2 copy_key(uint head, bool closed) {
    return closed ? nodes[head].keys.zw : nodes[head].keys.xy;
}

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
        votes[n] = ChainVote(vec4(0.0));
        ChainNode node = nodes[n];
        bool closed = (node.link.z & kClosed) != 0u;
        uint head = node.link.w, twin_head = nodes[n ^ 1u].link.w;
        uvec2 mine = copy_key(head, closed), theirs = copy_key(twin_head, closed);
        bool canonical = key_less(mine, theirs) ||
                         (mine == theirs && (key_less(nodes[head].keys.zw, nodes[twin_head].keys.zw) ||
                                             (nodes[head].keys.zw == nodes[twin_head].keys.zw && (n & 1u) == 0u)));
        if (!canonical) continue;
        uint flags = node.link.z | kCanonical;
        float length_px = uintBitsToFloat(heads[head].sums.x);
        bool drawn = length_px >= chain.min_stroke && (flags & kBehindEye) == 0u;
        if (drawn) flags |= kDrawn;
        nodes[n].link.z = flags;
        if (!drawn || chain.has_previous == 0) continue;

        vec2 a = node.ends.xy, b = node.ends.zw;
        vec2 middle = 0.5 * (a + b);
        ivec2 centre = ivec2(floor(middle - chain.viewport_origin));
        ivec2 size = textureSize(u_previous_ids, 0);
        float best = kMatchRadius;
        uint match = kNone;
        float along = 0.0;
        for (int dy = -2; dy <= 2; ++dy) {
            for (int dx = -2; dx <= 2; ++dx) {
                ivec2 texel = centre + ivec2(dx, dy);
                if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, size))) continue;
                uint id = texelFetch(u_previous_ids, texel, 0).r;
                if (id == 0u) continue;
                StrokeRecord p = previous[id - 1u];
                vec2 pa = p.ends.xy, pd = p.ends.zw - p.ends.xy;
                float pl2 = dot(pd, pd);
                float t = pl2 > 0.0 ? clamp(dot(middle - pa, pd) / pl2, 0.0, 1.0) : 0.0;
                float d = distance(middle, pa + t * pd);
                if (d < best || (d == best && match != kNone && id - 1u < match)) {
                    best = d;
                    match = id - 1u;
                    along = t;
                }
            }
        }
        if (match == kNone) continue;
        StrokeRecord p = previous[match];
        float s_change = p.param.y - p.param.x;
        float turn = dot(b - a, p.ends.zw - p.ends.xy) * s_change;
        if (turn == 0.0) continue;
        float direction = turn > 0.0 ? 1.0 : -1.0;
        float s_there = p.param.x + along * s_change;
        float arc_middle = node.rank.y + 0.5 * node.rank.x;
        votes[n] = ChainVote(vec4(s_there - direction * arc_middle, direction, best, uintBitsToFloat(match)));
        if (direction > 0.0)
            atomicAdd(heads[head].sums.y, 1u);
        else
            atomicAdd(heads[head].sums.z, 1u);
    }
}
