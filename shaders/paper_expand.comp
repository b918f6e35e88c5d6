#version 450 core
// Builds the paper's fin layout on the GPU from the EVO section: every EVO four times, each
// copy followed by its corner index (19 floats a vertex), and two triangles per edge. Runs
// over slices of the edges, the three buffers bound as ranges for the slice, so no buffer needs
// more than a slice's worth of storage-block size.

layout(local_size_x = 64) in;

// All three start at the slice's first edge.
layout(std430, binding = 0) readonly buffer EvoBuffer { float evo_floats[]; };      // 18 per edge
layout(std430, binding = 1) writeonly buffer CornerBuffer { float corner_floats[]; }; // 4 x 19 per edge
layout(std430, binding = 2) writeonly buffer IndexBuffer { uint indices[]; };        // 6 per edge

#include "paper_expand_block.glsl"

// The same split as the other modes (kCornerOfVertex in runtime/pass_outline.cpp).
const uint kCornerOfVertex[6] = uint[6](3u, 0u, 2u, 2u, 0u, 1u);

void main() {
    uint edge = gl_GlobalInvocationID.x;  // within the slice
    if (edge >= expand.edge_count) return;
    for (uint corner = 0u; corner < 4u; ++corner) {
        uint out_base = (edge * 4u + corner) * 19u;
        for (uint k = 0u; k < 18u; ++k) corner_floats[out_base + k] = evo_floats[edge * 18u + k];
        corner_floats[out_base + 18u] = float(corner);
    }
    for (uint i = 0u; i < 6u; ++i) indices[edge * 6u + i] = (expand.first_edge + edge) * 4u + kCornerOfVertex[i];
}
