// What the chain stage's shaders share (runtime/stroke_chains.h): the pass's segments and their
// links (its input), the nodes and the strokes (its output). A segment gives two nodes, one per
// direction: node 2s runs segment s from a to b, node 2s+1 from b to a. Linking the nodes of one
// direction gives every chain twice, once each way; list ranking runs on both copies at once and
// keeps one (the canonical copy), so no step has to agree on a direction first.
#ifndef INKFIN_CHAIN_COMMON_GLSL
#define INKFIN_CHAIN_COMMON_GLSL

#include "chain_block.glsl"
#include "contour_segment.glsl"
#include "chain_structs.glsl"

layout(std430, binding = 0) readonly buffer SegmentBuffer {
    Segment segments[];
};
// Per segment: the continuation at its a and at its b, `other_segment * 2 + other_end` (end 0
// is a), or kNone. Symmetric: the pass's link shader wrote both sides.
layout(std430, binding = 1) readonly buffer LinkBuffer {
    uvec2 links[];
};
layout(std430, binding = 2) readonly buffer SegmentCount {
    uint segment_vertex_count;  // the extraction's indirect draw count: 6 per segment
};


uint segment_count() {
    return min(segment_vertex_count / 6u, chain.capacity);
}
uint node_count() {
    return 2u * segment_count();
}

// Keys name a stroke's joints (contour_segment.glsl's `edges`): ordered as pairs.
bool key_less(uvec2 a, uvec2 b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
}

#endif
