#version 450 core
// One invocation: the work-group count of the chain stage's dispatches, of each ranking round,
// and the vertex count of its id lines, from the segment count the extraction wrote, so that no
// step waits for the CPU. A chain is at most as long as there are nodes, so the rounds past
// ceil(log2(nodes)) (rounded up to even, which leaves the ranking in the buffer the full count
// does) are dispatched with no work groups: the calls stay the same, the work follows the frame.
layout(local_size_x = 1) in;

#include "chain_common.glsl"

const int kJumpRounds = 24;  // StrokeChains::kJumpRounds

layout(std430, binding = 3) writeonly buffer Arguments {
    uint groups_x, groups_y, groups_z;  // glDispatchComputeIndirect
    uint line_count, line_instances, line_first, line_base_instance;  // glDrawArraysIndirect
    uint rounds[3 * kJumpRounds];       // each ranking round's glDispatchComputeIndirect
};

void main() {
    uint nodes = node_count();
    // Eight nodes an invocation: llvmpipe pays for every work group it starts, and a GPU still
    // gets a group per 512 nodes.
    uint groups = min((nodes + 511u) / 512u, 4096u);  // the shaders loop with a grid stride
    groups_x = groups;
    groups_y = 1u;
    groups_z = 1u;
    line_count = 2u * segment_count();
    line_instances = 1u;
    line_first = 0u;
    line_base_instance = 0u;
    int needed = 1;
    while (needed < kJumpRounds && (1u << uint(needed)) < nodes) ++needed;
    needed += needed & 1;
    for (int r = 0; r < kJumpRounds; ++r) {
        rounds[3 * r] = r < needed ? groups : 0u;
        rounds[3 * r + 1] = 1u;
        rounds[3 * r + 2] = 1u;
    }
}
