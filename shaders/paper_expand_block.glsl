// paper_expand.comp's uniforms: the slice of edges one dispatch expands;
// runtime/uniform_blocks.h's PaperExpandBlock in C++.
#include "uniform_bindings.glsl"

layout(std140, binding = INKFIN_PAPER_EXPAND_BLOCK) uniform PaperExpandBlock {
    uint first_edge;  // of the slice: index values are for the whole buffer
    uint edge_count;  // in the slice
} expand;
