#version 450 core
// s at each joint once: a node's s at its end becomes its successor's at its start, so the
// texture runs on across the joint where the offsets of the two differ a little. At a closed chain's seam (the
// successor is the head) and at an open end the node keeps its own.
layout(local_size_x = 64) in;

#include "chain_common.glsl"

layout(std430, binding = 9) buffer Strokes {
    StrokeRecord strokes[];
};

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
        uvec4 info = strokes[n].info;
        if ((info.x & kDrawn) == 0u || info.w == kNone || info.w == info.y) continue;
        if ((strokes[info.w].info.x & kDrawn) == 0u) continue;
        // A jump larger than the node is a seam (two strokes of the last frame met here): the
        // texture restarts rather than being squeezed over one node.
        float next_start = strokes[info.w].param.x, own_end = strokes[n].param.y;
        float node_length = distance(strokes[n].ends.xy, strokes[n].ends.zw);
        if (abs(next_start - own_end) <= 0.5 * node_length + 1.0) strokes[n].param.y = next_start;
    }
}
