#version 450 core
// List ranking, the sums: one round of pointer jumping (Wyllie's), adding what the node reached
// back to has summed and taking over its reach. After enough rounds every node holds the pixel
// length from its chain's head to its start, the head, and the nearest node before it with a
// match (its own reach's when it has one: that is nearer than the one reached back to's).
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
            precise float summed = uintBitsToFloat(j.step.z) + uintBitsToFloat(back.step.z);
            j.step = uvec4(back.step.x, back.step.y, floatBitsToUint(summed), j.step.w != kNone ? j.step.w : back.step.w);
        }
        jump_to[n] = j;
    }
}
