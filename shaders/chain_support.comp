#version 450 core
// Per chain, how many of its matched nodes agree with each of its four candidate offsets
// (chain_vote.comp): chain_final.comp takes the best supported as the chain's own.
layout(local_size_x = 64) in;

#include "chain_common.glsl"

layout(std430, binding = 3) readonly buffer Nodes {
    ChainNode nodes[];
};
layout(std430, binding = 6) buffer Heads {
    ChainHead heads[];
};
layout(std430, binding = 7) readonly buffer Votes {
    ChainVote votes[];
};

#include "chain_offsets.glsl"

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
        if ((nodes[n].link.z & kDrawn) == 0u) continue;
        float direction = votes[n].vote.y, own;
        if (!offset_of(n, direction, own)) continue;
        uint head = nodes[n].link.w;
        float tolerance = offset_tolerance(uintBitsToFloat(heads[head].sums.x));
        for (int k = 0; k < 4; ++k) {
            float candidate;
            if (offset_of(heads[head].candidates[k], direction, candidate) && abs(own - candidate) <= tolerance)
                atomicAdd(heads[head].support[k], 1u);
        }
    }
}
