#version 450 core
// List ranking, the cut and the first step of the sums: a node still reaching back after the
// cycle search is on a closed chain, and the one that starts at that chain's least key becomes
// its head (a deterministic choice: keys name joints, not the order the GPU stored segments).
// Each node then starts summing the lengths before it: its predecessor's, reaching back to it;
// and looking for the nearest node before it with a match: its predecessor, if that has one.
layout(local_size_x = 64) in;

#include "chain_common.glsl"
#include "chain_jump_buffers.glsl"

layout(std430, binding = 3) buffer Nodes {
    ChainNode nodes[];
};
layout(std430, binding = 7) readonly buffer Votes {
    ChainVote votes[];
};

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
        ChainJump searched = jump_from[n];
        bool closed = searched.step.x != kNone;
        uint before = nodes[n].link.x;
        if (closed) {
            nodes[n].link.z |= kClosed;
            if (searched.key.xy == nodes[n].keys.xy) before = kNone;  // the cut
        }
        float summed = before == kNone ? 0.0 : nodes[before].rank.x;
        uint matched = before != kNone && votes[before].vote.y != 0.0 ? before : kNone;
        jump_to[n] = ChainJump(uvec4(before, before == kNone ? n : before, floatBitsToUint(summed), matched), uvec4(0u));
    }
}
