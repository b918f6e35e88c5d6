#version 450 core
// The outline's segments, every frame: one invocation per unique edge (a grid stride covers any
// mesh) asks the fins' own rule (fin_rule.glsl's edge_is_outlined: silhouettes, boundaries,
// creases, the simplification's drop) whether the outline draws the edge, and appends each drawn
// edge to the segment buffer with the count of an indirect draw (6 vertices per segment), as
// contour_extract.comp does for the surface strokes. Like the fins, it keeps the edges the
// surface hides (a silhouette behind the model, a crease seen through it on an open mesh): the
// depth test hides their ink. outline_link.comp then links the segments' ends at shared vertices.
//
// The edge is read as the fins read it: from the EVO section (here as a texture buffer, which has
// no storage block size limit), or, for a posed mesh, through EDGE from the posed welded vertices
// (evo_from_edges.glsl). Each end's key is its welded vertex, from the key buffer at binding 7:
// EDGE itself when the mesh is animated (8 words an edge), else GpuMesh::edge_vertices (2).

layout(local_size_x = 64) in;

#include "fin_rule.glsl"
#include "evo_from_edges.glsl"
#include "outline_segments_block.glsl"
#include "contour_segment.glsl"

layout(binding = 4) uniform samplerBuffer u_evos;  // the EVO section as RGB32F: 6 texels an edge

layout(std430, binding = 2) writeonly buffer SegmentBuffer {
    Segment segments[];
};
layout(std430, binding = 3) buffer Commands {
    uint draw_vertex_count;  // glDrawArraysIndirect's count: 6 per segment found (stored or not)
    uint draw_instance_count;
    uint draw_first;
    uint draw_base_instance;
    uint link_groups_x;      // glDispatchComputeIndirect's groups for outline_link.comp: enough for
    uint link_groups_y;      // every stored segment's two ends, so linking costs what the
    uint link_groups_z;      // segments cost, not the mesh
};

const uint kVertexEndKey = 0xfffffffeu;  // an end's key is (welded vertex, this)
const uint kLinkGroupSize = 64u;         // outline_link.comp's local_size_x
const uint kMaxLinkGroups = 65535u;      // the least any GL dispatches; outline_link.comp strides past it

Evo file_evo(uint edge) {
    int at = 6 * int(edge);
    return Evo(texelFetch(u_evos, at).xyz, texelFetch(u_evos, at + 1).xyz, texelFetch(u_evos, at + 2).xyz,
               texelFetch(u_evos, at + 3).xyz, texelFetch(u_evos, at + 4).xyz, texelFetch(u_evos, at + 5).xyz);
}

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint e = gl_GlobalInvocationID.x; e < fins.edge_count; e += stride) {
        Evo evo = fins.evo_from_edges == 1u ? evo_from_edges(e) : file_evo(e);
        if (!edge_is_outlined(evo, e)) continue;
        uint slot = atomicAdd(draw_vertex_count, 6u) / 6u;
        if (slot >= outline_segments.capacity) continue;  // full: counted, not stored
        uint key = outline_segments.key_stride * e;
        segments[slot] = Segment(vec4(evo.v0, 0.0), vec4(evo.v1, 0.0),
                                 uvec4(fin_edge_words[key], kVertexEndKey, fin_edge_words[key + 1u], kVertexEndKey),
                                 uvec4(0u));
        atomicMax(link_groups_x, min((2u * (slot + 1u) + kLinkGroupSize - 1u) / kLinkGroupSize, kMaxLinkGroups));
    }
}
