#version 450 core
// Per chain, the representative vote: of the votes for the direction most votes chose, the one
// whose match was nearest (ties: the lower node). The offset is then the mean of the votes that
// agree with it (chain_vote_mean.comp), so a few matches on a neighbouring stroke do not move it.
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

float majority(uint head) {
    return heads[head].sums.y >= heads[head].sums.z ? 1.0 : -1.0;
}

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
        ChainVote v = votes[n];
        if (v.vote.y == 0.0) continue;
        uint head = nodes[n].link.w;
        if (v.vote.y != majority(head)) continue;
        uint quality = min(uint(v.vote.z * 64.0), 255u);
        atomicMin(heads[head].sums.w, (quality << 24) | (n & 0xffffffu));
    }
}
