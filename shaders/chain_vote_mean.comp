#version 450 core
// Per chain, the votes within kAgree pixels of the representative's (chain_vote_pick.comp) are
// summed, as differences from it in fixed point (integer atomics are exact and their sum does
// not depend on the order). On a closed chain votes are compared round the loop: one that lands
// a chain's length away voted for the same s.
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

const float kAgree = 2.0;         // pixels
const float kFixedPoint = 1024.0; // steps per pixel

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
        ChainVote v = votes[n];
        if (v.vote.y == 0.0) continue;
        uint head = nodes[n].link.w;
        uint representative = heads[head].sums.w;
        if (representative == kNone) continue;
        ChainVote r = votes[representative & 0xffffffu];
        if (v.vote.y != r.vote.y) continue;
        float d = v.vote.x - r.vote.x;
        if ((nodes[n].link.z & kClosed) != 0u) {
            float loop = uintBitsToFloat(heads[head].sums.x);
            if (loop > 0.0) d -= loop * round(d / loop);
        }
        if (abs(d) > kAgree) continue;
        atomicAdd(heads[head].trim.x, int(round(d * kFixedPoint)));
        atomicAdd(heads[head].trim.y, 1);
    }
}
