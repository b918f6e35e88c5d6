#version 450 core
// List ranking, the cycle search: one round of pointer jumping, each node's step reaching back
// twice as far and keeping the least start key on the way. After enough rounds (more than the
// log2 of the longest chain) a node still reaching back is on a closed chain, and knows its
// least key.
layout(local_size_x = 64) in;

#include "chain_common.glsl"
#include "chain_jump_buffers.glsl"

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
        ChainJump j = jump_from[n];
        if (j.step.x != kNone) {
            ChainJump back = jump_from[j.step.x];
            if (key_less(back.key.xy, j.key.xy)) j.key.xy = back.key.xy;
            j.step.x = back.step.x;
        }
        jump_to[n] = j;
    }
}
