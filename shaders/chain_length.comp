#version 450 core
// After ranking: each node keeps its head, its distance from it and its nearest matched node
// before it, and offers the distance to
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
        float arc = uintBitsToFloat(ranked.step.z);
        nodes[n].link.w = ranked.step.y;
        nodes[n].rank.y = arc;
        nodes[n].near.x = ranked.step.w;
        precise float reach = arc + nodes[n].rank.x;
        atomicMax(heads[ranked.step.y].sums.x, floatBitsToUint(reach));
    }
}
