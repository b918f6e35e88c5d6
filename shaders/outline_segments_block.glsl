// The outline's segments' own uniforms (outline_extract.comp, outline_link.comp), beside
// frame_block.glsl's and the fins' block (fin_block.glsl: the rule of which edges are drawn);
// runtime/uniform_blocks.h's OutlineSegmentsBlock in C++.
#include "uniform_bindings.glsl"

layout(std140, binding = INKFIN_OUTLINE_SEGMENTS_BLOCK) uniform OutlineSegmentsBlock {
    uint capacity;    // segments the buffer holds (the count may pass it)
    uint key_stride;  // words per edge in the edge key buffer: 2 (GpuMesh::edge_vertices) or 8 (EDGE)
    uint phase;       // outline_link.comp: 0 gathers the ends at each vertex, 1 pairs them
} outline_segments;
