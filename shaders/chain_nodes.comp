#version 450 core
// List ranking, step 0: a node per direction of each segment, its neighbours from the links, its
// screen ends and length, whether its ends are seen, its match in the last frame's strokes
// (chain_match.glsl), and the ranking's first step (chain_rank.comp).
layout(local_size_x = 64) in;

#include "frame_block.glsl"
#include "chain_common.glsl"
#include "chain_history.glsl"
#include "chain_match.glsl"
#include "chain_visibility.glsl"

layout(std430, binding = 3) writeonly buffer Nodes {
    ChainNode nodes[];
};
layout(std430, binding = 5) writeonly buffer JumpTo {
    ChainJump jump_to[];
};
layout(std430, binding = 6) writeonly buffer Heads {
    ChainHead heads[];
};
layout(std430, binding = 7) writeonly buffer Votes {
    ChainVote votes[];
};

// The node that ends where `link` (a segment end) is: it runs that segment toward that end.
uint node_into(uint link) {
    return link == kNone ? kNone : (link & ~1u) + (1u - (link & 1u));
}

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
        uint s = n >> 1u;
        bool backward = (n & 1u) != 0u;
        Segment g = segments[s];
        vec3 start = backward ? g.b.xyz : g.a.xyz;
        vec3 end = backward ? g.a.xyz : g.b.xyz;
        uint start_link = backward ? links[s].y : links[s].x;
        uint end_link = backward ? links[s].x : links[s].y;
        vec4 c0 = frame.view_projection * vec4(start, 1.0);
        vec4 c1 = frame.view_projection * vec4(end, 1.0);
        uint flags = 0u;
        vec4 ends = vec4(0.0);
        vec2 depths = vec2(1.0);
        float len = 0.0;
        if (c0.w > 0.0 && c1.w > 0.0) {
            vec3 n0 = c0.xyz / c0.w, n1 = c1.xyz / c1.w;
            ends = vec4((n0.xy * 0.5 + 0.5) * frame.viewport + chain.viewport_origin,
                        (n1.xy * 0.5 + 0.5) * frame.viewport + chain.viewport_origin);
            depths = vec2(n0.z, n1.z) * 0.5 + 0.5;
            len = distance(ends.xy, ends.zw);
            if (seen(ends.xy, depths.x)) flags |= kSeenStart;
            if (seen(ends.zw, depths.y)) flags |= kSeenEnd;
        } else {
            flags |= kBehindEye;
        }
        ChainNode node;
        node.ends = ends;
        // The next node leaves from the end `end_link` names, so it is that end's own node.
        node.link = uvec4(node_into(start_link), end_link, flags, n);
        node.keys = backward ? uvec4(g.edges.zw, g.edges.xy) : g.edges;
        node.rank = vec4(len, 0.0, depths);
        node.near = uvec4(kNone);
        nodes[n] = node;
        heads[n] = ChainHead(uvec4(0u), uvec4(kNone), uvec4(0u));
        // Only a seen node looks for its match: a hidden one would find the line in front of it.
        bool matchable = chain.has_previous != 0 && (flags & (kSeenStart | kSeenEnd)) == (kSeenStart | kSeenEnd);
        ChainVote vote = matchable ? match_in_history(ends.xy, ends.zw) : ChainVote(vec4(0.0));
        votes[n] = vote;
        // Ranking starts with the node alone in its reach.
        jump_to[n] = ChainJump(uvec4(node.link.x, n, floatBitsToUint(len), vote.vote.y != 0.0 ? n : kNone),
                               uvec4(node.keys.xy, n, floatBitsToUint(0.0)), uvec4(floatBitsToUint(len), 0u, 0u, 0u));
    }
}
