#version 450 core
// One invocation: the work-group count of the chain stage's dispatches and the vertex count of
// its id lines, from the segment count the extraction wrote, so that no step waits for the CPU.
layout(local_size_x = 1) in;

#include "chain_common.glsl"

layout(std430, binding = 3) writeonly buffer Arguments {
    uint groups_x, groups_y, groups_z;  // glDispatchComputeIndirect
    uint line_count, line_instances, line_first, line_base_instance;  // glDrawArraysIndirect
};

void main() {
    groups_x = min((node_count() + 63u) / 64u, 4096u);  // the shaders loop with a grid stride
    groups_y = 1u;
    groups_z = 1u;
    line_count = 2u * segment_count();
    line_instances = 1u;
    line_first = 0u;
    line_base_instance = 0u;
}
