#version 450 core
// List ranking: one round of pointer jumping (Wyllie's), each node's reach taking in the reach of
// the node it goes back to. After enough rounds (more than the log2 of the longest chain) a node
// of an open chain reaches back to its chain's start: it knows the head and, from the reach's
// length, its arc length from it. A node still reaching back is on a closed chain; its reach has
// gone round the loop, so it knows the loop's least start key, the node that starts there (the
// head: keys name joints, so the cut does not depend on the order the GPU stored segments) and
// its arc length from that node's start. Both are found in the same rounds. Each node also keeps
// the nearest node before it (round the loop too) that found a match in the last frame.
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
            if (key_less(back.key.xy, j.key.xy)) {
                // From the back reach's least key to this node's start: to the start of the node
                // reached back to, that node, and this reach but this node itself.
                precise float from_least = uintBitsToFloat(back.key.w) + uintBitsToFloat(back.self.x) +
                                           (uintBitsToFloat(j.step.z) - uintBitsToFloat(j.self.x));
                j.key = uvec4(back.key.xyz, floatBitsToUint(from_least));
            }
            precise float reach = uintBitsToFloat(j.step.z) + uintBitsToFloat(back.step.z);
            j.step = uvec4(back.step.x, back.step.y, floatBitsToUint(reach), j.step.w != kNone ? j.step.w : back.step.w);
        }
        jump_to[n] = j;
    }
}
