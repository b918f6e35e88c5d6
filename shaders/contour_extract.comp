#version 450 core
// Stroke extraction, every frame: one invocation per triangle finds where the per-vertex
// function (contour_vertex_values.comp: the shadow's n.l - alpha + ragged, or the silhouette's
// n.v) changes sign along its edges, and joins the two crossings into a segment, appended to the
// segment buffer with the draw count of an indirect draw (6 vertices per segment).
//
// Watertight by construction: a vertex is lit or not by the sign of its one value, so a
// triangle has 0 or 2 crossing edges, and the crossing on an edge is computed from the edge's
// two endpoints in a canonical order (smaller vertex index first) with `precise` arithmetic,
// so the two triangles sharing the edge write bit-identical points. Chains therefore meet
// exactly, with no CPU walk. The silhouette's segments are then laid on the smooth surface the
// normals describe, each as a few pieces (see curved_edge_point).

layout(local_size_x = 64) in;

#include "contour_block.glsl"

layout(std430, binding = 0) readonly buffer VertexBuffer {
    float vertex_floats[];  // 6 per vertex: position, normal (the file's VERT section)
};
layout(std430, binding = 1) readonly buffer TriangleBuffer {
    uint triangle_indices[];  // 3 per triangle (the file's TRIS section)
};
#include "contour_segment.glsl"
layout(std430, binding = 2) writeonly buffer SegmentBuffer {
    Segment segments[];
};
layout(std430, binding = 3) buffer DrawCommand {
    uint draw_vertex_count;  // glDrawArraysIndirect's count: 6 per segment
    uint draw_instance_count;
    uint draw_first;
    uint draw_base_instance;
};
layout(std430, binding = 4) readonly buffer ValueBuffer {
    float vertex_values[];  // contour_vertex_values.comp's, this frame
};
layout(std430, binding = 5) readonly buffer BoundaryBuffer {
    uint triangle_boundary_edges[];  // per triangle: bit k, edge (v[k], v[k+1]) is a boundary
};
// Per triangle, this frame: its first segment's slot (its pieces follow it), or 0xffffffff;
// what contour_link.comp links the chains by. Written for every triangle, so never cleared.
layout(std430, binding = 6) writeonly buffer TriangleSegments {
    uint triangle_segment[];
};

vec3 vertex_position(uint v) {
    return vec3(vertex_floats[6 * v], vertex_floats[6 * v + 1], vertex_floats[6 * v + 2]);
}
vec3 vertex_normal(uint v) {
    return vec3(vertex_floats[6 * v + 3], vertex_floats[6 * v + 4], vertex_floats[6 * v + 5]);
}

// The stroke parameter is a function of the point alone, so both segments at a joint agree on it.
float stroke_parameter(vec3 p) {
    vec3 q = p - contour.param_center;
    return atan(dot(q, contour.param_axis_y), dot(q, contour.param_axis_x));
}

// Where along edge (lo, hi) (lo < hi) the interpolated function crosses zero, from lo.
float crossing_fraction(float f_lo, float f_hi) {
    precise float t = f_lo / (f_lo - f_hi);
    return t;
}

// The point at fraction t from lo on the flat edge.
vec3 flat_edge_point(uint lo, uint hi, float t) {
    vec3 p_lo = vertex_position(lo), p_hi = vertex_position(hi);
    precise vec3 p = p_lo + t * (p_hi - p_lo);
    return p;
}

// The silhouette is placed on the smooth surface the vertex normals describe, not on the flat
// triangles: Vlachos et al.'s PN triangles (2001), whose boundary curves depend on an edge's two
// vertices alone (so neighbours share them, and here compute them in the canonical order, bit
// for bit). The zero set itself is still Hertzmann & Zorin's, found on the flat mesh.
vec3 pn_edge_control(vec3 p_from, vec3 n_from, vec3 p_to) {
    return (2.0 * p_from + p_to - dot(p_to - p_from, n_from) * n_from) / 3.0;
}

vec3 curved_edge_point(uint lo, uint hi, float t) {
    vec3 p0 = vertex_position(lo), p1 = vertex_position(hi);
    vec3 n0 = vertex_normal(lo), n1 = vertex_normal(hi);
    vec3 b01 = pn_edge_control(p0, n0, p1), b10 = pn_edge_control(p1, n1, p0);
    float s = 1.0 - t;
    precise vec3 p = s * s * s * p0 + 3.0 * s * s * t * b01 + 3.0 * s * t * t * b10 + t * t * t * p1;
    return p;
}

// The PN triangle over corners p[0..2] with normals n[0..2] at barycentric weights w.
vec3 curved_triangle_point(vec3 p[3], vec3 n[3], vec3 w) {
    vec3 b210 = pn_edge_control(p[0], n[0], p[1]), b120 = pn_edge_control(p[1], n[1], p[0]);
    vec3 b021 = pn_edge_control(p[1], n[1], p[2]), b012 = pn_edge_control(p[2], n[2], p[1]);
    vec3 b102 = pn_edge_control(p[2], n[2], p[0]), b201 = pn_edge_control(p[0], n[0], p[2]);
    vec3 e = (b210 + b120 + b021 + b012 + b102 + b201) / 6.0;
    vec3 v = (p[0] + p[1] + p[2]) / 3.0;
    vec3 b111 = e + 0.5 * (e - v);
    return w.x * w.x * w.x * p[0] + w.y * w.y * w.y * p[1] + w.z * w.z * w.z * p[2] +
           3.0 * (w.x * w.x * w.y * b210 + w.x * w.y * w.y * b120 + w.x * w.x * w.z * b201 +
                  w.y * w.y * w.z * b021 + w.x * w.z * w.z * b102 + w.y * w.z * w.z * b012) +
           6.0 * w.x * w.y * w.z * b111;
}

const int kMaxPieces = 8;
// The key of a joint inside a triangle (the dump's "edge"): unique, and never a vertex pair,
// whose second index is always below the vertex count.
uvec2 interior_joint(uint triangle, int piece) {
    return uvec2(triangle * uint(kMaxPieces) + uint(piece), 0xffffffffu);
}

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    bool curved = contour.pieces > 1;
    for (uint t = gl_GlobalInvocationID.x; t < contour.triangle_count; t += stride) {
        uint v[3] = uint[3](triangle_indices[3 * t], triangle_indices[3 * t + 1], triangle_indices[3 * t + 2]);
        float f[3] = float[3](vertex_values[v[0]], vertex_values[v[1]], vertex_values[v[2]]);
        bool lit[3] = bool[3](f[0] >= 0.0, f[1] >= 0.0, f[2] >= 0.0);
        vec4 ends[2];
        vec3 flat_ends[2];
        vec3 weights[2];  // the crossings' barycentric weights in this triangle
        uvec2 edge_of[2];
        uint free_ends = 0u;
        uint boundary = contour.has_boundary != 0 ? triangle_boundary_edges[t] : 0u;
        int count = 0;
        for (int k = 0; k < 3; ++k) {
            int k1 = (k + 1) % 3;
            if (lit[k] == lit[k1]) continue;
            uint lo = min(v[k], v[k1]), hi = max(v[k], v[k1]);
            float along = crossing_fraction(v[k] < v[k1] ? f[k] : f[k1], v[k] < v[k1] ? f[k1] : f[k]);
            flat_ends[count] = flat_edge_point(lo, hi, along);
            vec3 p = curved ? curved_edge_point(lo, hi, along) : flat_ends[count];
            ends[count] = vec4(p, stroke_parameter(p));
            vec3 w = vec3(0.0);
            w[k] = v[k] == lo ? 1.0 - along : along;
            w[k1] = 1.0 - w[k];
            weights[count] = w;
            edge_of[count] = uvec2(lo, hi);
            if ((boundary & (1u << uint(k))) != 0u) free_ends |= 1u << uint(count);
            ++count;
        }
        triangle_segment[t] = 0xffffffffu;
        if (count != 2) continue;  // 0 (no sign change) or, by parity, never anything else
        if (!curved) {
            uint slot = atomicAdd(draw_vertex_count, 6u) / 6u;
            if (slot >= contour.capacity) continue;  // full: counted, not stored (the stroke shader skips it)
            triangle_segment[t] = slot;
            segments[slot] = Segment(ends[0], ends[1], uvec4(edge_of[0], edge_of[1]), uvec4(free_ends, 0u, 0u, 0u));
            continue;
        }
        // On the curved patch the segment becomes a short polyline, its joints computed once.
        int pieces = min(contour.pieces, kMaxPieces);
        vec3 corner_p[3] = vec3[3](vertex_position(v[0]), vertex_position(v[1]), vertex_position(v[2]));
        vec3 corner_n[3] = vec3[3](vertex_normal(v[0]), vertex_normal(v[1]), vertex_normal(v[2]));
        uint slot = atomicAdd(draw_vertex_count, 6u * uint(pieces)) / 6u;
        if (slot + uint(pieces) > contour.capacity) continue;
        triangle_segment[t] = slot;
        vec4 from = ends[0];
        vec3 from_lift = ends[0].xyz - flat_ends[0];
        uvec2 from_key = edge_of[0];
        for (int i = 1; i <= pieces; ++i) {
            vec4 to;
            vec3 to_lift;
            uvec2 to_key;
            if (i == pieces) {
                to = ends[1];
                to_lift = ends[1].xyz - flat_ends[1];
                to_key = edge_of[1];
            } else {
                vec3 w = mix(weights[0], weights[1], float(i) / float(pieces));
                vec3 p = curved_triangle_point(corner_p, corner_n, w);
                to = vec4(p, stroke_parameter(p));
                to_lift = p - (w.x * corner_p[0] + w.y * corner_p[1] + w.z * corner_p[2]);
                to_key = interior_joint(t, i);
            }
            uint piece_free = (i == 1 ? free_ends & 1u : 0u) | (i == pieces ? free_ends & 2u : 0u);
            uvec4 info = uvec4(piece_free, packHalf2x16(from_lift.xy), packHalf2x16(vec2(from_lift.z, to_lift.x)),
                               packHalf2x16(to_lift.yz));
            segments[slot + uint(i - 1)] = Segment(from, to, uvec4(from_key, to_key), info);
            from = to;
            from_lift = to_lift;
            from_key = to_key;
        }
    }
}
