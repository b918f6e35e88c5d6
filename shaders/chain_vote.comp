#version 450 core
// Which copy of each chain is kept, which chains are drawn (--min-stroke), which way s runs
// along each (the direction most of its matched nodes saw s run in the last frame; a new chain:
// from its head), and four of its matched nodes as candidates for the chain's offset (the
// least node of each residue mod 4: spread over the chain, whatever its order).
layout(local_size_x = 64) in;

#include "chain_common.glsl"

layout(std430, binding = 3) buffer Nodes {
    ChainNode nodes[];
};
layout(std430, binding = 6) buffer Heads {
    ChainHead heads[];
};
layout(std430, binding = 7) readonly buffer Votes {
    ChainVote votes[];
};

// The key a chain copy is compared by: where an open copy starts, or, for a closed one (whose
// two copies start at the same key), where its head ends.
uvec2 copy_key(uint head, bool closed) {
    return closed ? nodes[head].keys.zw : nodes[head].keys.xy;
}

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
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
        if (length_px >= chain.min_stroke && (flags & kBehindEye) == 0u) flags |= kDrawn;
        nodes[n].link.z = flags;
        float direction = votes[n].vote.y;
        if ((flags & kDrawn) == 0u || direction == 0.0) continue;
        if (direction > 0.0)
            atomicAdd(heads[head].sums.y, 1u);
        else
            atomicAdd(heads[head].sums.z, 1u);
        atomicMin(heads[head].candidates[n & 3u], n);
    }
}
