#version 450 core
// After ranking: each node keeps whether its chain is closed, its head, its distance from it and
// its nearest matched node before it, and offers the distance to
// its own end as its chain's length (the largest offer is the length: atomicMax on the bits of a
// positive float orders as the float does).
layout(local_size_x = 64) in;

#include "chain_common.glsl"
#include "chain_jump_buffers.glsl"

layout(std430, binding = 3) buffer Nodes {
    ChainNode nodes[];
};
layout(std430, binding = 6) buffer Heads {
    ChainHead heads[];
};

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
        ChainJump ranked = jump_from[n];
        bool closed = ranked.step.x != kNone;
        uint head = closed ? ranked.key.z : ranked.step.y;
        float length_px = uintBitsToFloat(ranked.self.x);
        float arc = closed ? uintBitsToFloat(ranked.key.w) : uintBitsToFloat(ranked.step.z) - length_px;
        if (closed) nodes[n].link.z |= kClosed;
        nodes[n].link.w = head;
        nodes[n].rank.y = arc;
        // The nearest matched node strictly before this one: its predecessor's, reach included.
        uint before = nodes[n].link.x;
        nodes[n].near.x = before != kNone ? jump_from[before].step.w : kNone;
        precise float reach = arc + length_px;
        atomicMax(heads[head].sums.x, floatBitsToUint(reach));
    }
}
