#version 450 core
// Links the outline's segments (outline_extract.comp) where they meet: two ends that share a
// welded vertex continue each other. Two dispatches of this program, one invocation per stored
// segment end (end i is segment i / 2's a when i is even, its b when odd), sized on the GPU by the
// extraction (glDispatchComputeIndirect), so a frame costs what its segments cost, not the mesh:
//   phase 0  every end writes "no link" for itself and enters its vertex's table: a count per
//            welded vertex (atomicAdd) and kTableSize slots; an end past the slots is left free.
//   phase 1  the end in slot 0 of a vertex (one invocation per vertex met) reads the table, sets
//            the vertex's count back to 0 (so the table is zero again for the next frame without a
//            clear: only the vertices this frame touched were counted) and pairs the ends:
//              1 end       a line ends there;
//              2 ends      they continue each other, whatever the angle;
//              3 to 8      a junction: the pair whose screen directions, from the vertex outward,
//                          are most nearly opposite (the straightest continuation) is linked
//                          first, then the best of the rest, and so on, while the turn from one
//                          to the other is under kMaxTurnDeg; the rest end there;
//              more than 8 none is linked.
//
// Links are written as the chain stage reads them (runtime/outline_segments.h): per segment a
// uvec2 (a's, b's), each other_segment * 2 + other_end or kNoLink, and symmetric, since both
// halves of a pair are written by the one invocation that pairs them. They depend on the
// segments, not on the order the atomics handed out slots: a junction's choice is a function
// of the ends' directions and their far vertices alone (ties go to the smaller far-vertex pair).
// An end left without a link by the rule gets its free bit (Segment.info.x bit 0 for a, 1 for
// b): the line ends there.

layout(local_size_x = 64) in;

#include "frame_block.glsl"
#include "outline_segments_block.glsl"
#include "contour_segment.glsl"

layout(std430, binding = 2) buffer SegmentBuffer {
    Segment segments[];
};
layout(std430, binding = 3) readonly buffer Commands {
    uint draw_vertex_count;  // 6 per segment found (outline_extract.comp)
};
layout(std430, binding = 0) writeonly buffer Links {
    uint links[];  // per end (2 per segment): other_segment * 2 + other_end, or kNoLink
};
layout(std430, binding = 1) buffer EndCounts {
    uint end_counts[];  // per welded vertex: the ends met there this frame; 0 between frames
};
layout(std430, binding = 4) buffer EndSlots {
    uint end_slots[];  // kTableSize per welded vertex: the ends met there (valid below its count)
};

const uint kTableSize = 8u;
const uint kNoLink = 0xffffffffu;
// A junction's ends are paired only where the line turns by less than this from one to the other
// (a straight continuation turns 0, a hairpin 180): a corner of a cube's outline seen corner-on
// (a turn of 60) or a right-angled corner (90) continues, a spike folding back on itself does not.
const float kMaxTurnDeg = 120.0;
// The cosine of the angle between two outward directions, counted in steps of 1 / kCosineSteps:
// directions equal but for rounding (a symmetric junction's three arms) tie exactly, and the tie
// goes to the far vertices' key, not to float noise.
const float kCosineSteps = 4096.0;
// cos(180 - kMaxTurnDeg) in steps: a pair is linked while its cosine is below this.
const int kMaxCosineStep = int(roundEven(cos(radians(180.0 - kMaxTurnDeg)) * kCosineSteps));

uint segment_count() {
    return min(draw_vertex_count / 6u, outline_segments.capacity);
}

// The welded vertex at end `end` and the one at the segment's other end.
uint end_vertex(uint end) {
    return segments[end >> 1u].edges[(end & 1u) * 2u];
}
uint far_vertex(uint end) {
    return segments[end >> 1u].edges[2u - (end & 1u) * 2u];
}

void mark_free(uint end) {
    atomicOr(segments[end >> 1u].info.x, 1u << (end & 1u));
}

vec2 pixel(vec3 p) {
    vec4 c = frame.view_projection * vec4(p, 1.0);  // w > 0: the extraction left out edges behind the eye
    return (c.xy / c.w * 0.5 + 0.5) * frame.viewport;
}

// The screen direction from the end's vertex along its segment; 0 where the segment is a point
// on the screen (seen end-on), which then pairs as if at a right angle to everything.
vec2 outward(uint end) {
    Segment s = segments[end >> 1u];
    bool at_a = (end & 1u) == 0u;
    vec2 d = pixel(at_a ? s.b.xyz : s.a.xyz) - pixel(at_a ? s.a.xyz : s.b.xyz);
    float len = length(d);
    return len > 1e-6 ? d / len : vec2(0.0);
}

void link(uint end, uint other) {
    links[end] = other;
    links[other] = end;
}

void pair_by_direction(uint vertex, uint count) {
    uint ends[kTableSize];
    uint far[kTableSize];
    vec2 dir[kTableSize];
    bool paired[kTableSize];
    for (uint k = 0u; k < count; ++k) {
        ends[k] = end_slots[vertex * kTableSize + k];
        far[k] = far_vertex(ends[k]);
        dir[k] = outward(ends[k]);
        paired[k] = false;
    }
    for (uint made = 0u; made < kTableSize / 2u; ++made) {
        int best_i = -1, best_j = -1, best_step = 0;
        uvec2 best_key = uvec2(0u);
        for (uint i = 0u; i < count; ++i) {
            if (paired[i]) continue;
            for (uint j = i + 1u; j < count; ++j) {
                if (paired[j]) continue;
                // Each pair in one order (its smaller far vertex first), whatever slots it came in.
                bool swap = far[j] < far[i];
                int step = int(roundEven(dot(swap ? dir[j] : dir[i], swap ? dir[i] : dir[j]) * kCosineSteps));
                uvec2 key = uvec2(min(far[i], far[j]), max(far[i], far[j]));
                bool better = best_i < 0 || step < best_step ||
                              (step == best_step && (key.x < best_key.x || (key.x == best_key.x && key.y < best_key.y)));
                if (better) {
                    best_i = int(i);
                    best_j = int(j);
                    best_step = step;
                    best_key = key;
                }
            }
        }
        if (best_i < 0 || best_step >= kMaxCosineStep) break;
        link(ends[best_i], ends[best_j]);
        paired[best_i] = true;
        paired[best_j] = true;
    }
    for (uint k = 0u; k < count; ++k)
        if (!paired[k]) mark_free(ends[k]);
}

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint end_count = 2u * segment_count();
    for (uint end = gl_GlobalInvocationID.x; end < end_count; end += stride) {
        uint vertex = end_vertex(end);
        if (outline_segments.phase == 0u) {
            links[end] = kNoLink;
            uint slot = atomicAdd(end_counts[vertex], 1u);
            if (slot < kTableSize) end_slots[vertex * kTableSize + slot] = end;
            else mark_free(end);
            continue;
        }
        if (end_slots[vertex * kTableSize] != end) continue;  // the vertex is slot 0's to pair
        uint count = end_counts[vertex];
        end_counts[vertex] = 0u;
        if (count == 1u) {
            mark_free(end);
        } else if (count == 2u) {
            link(end, end_slots[vertex * kTableSize + 1u]);
        } else if (count <= kTableSize) {
            pair_by_direction(vertex, count);
        } else {
            for (uint k = 0u; k < kTableSize; ++k) mark_free(end_slots[vertex * kTableSize + k]);
        }
    }
}
