#version 450 core
// Each drawn node's stroke record: s at its start, whether its ends are seen, its chain's
// direction of s. A node that found a match keeps the s the last frame had there: s at its
// middle is the match's, and s runs by arc length (in pixels) from there; one without a match
// takes the offset (s minus arc length) of the nearest matched nodes before and after it along
// the chain, in proportion. Where two strokes of the last frame joined, each part keeps its s and
// the seam between heals: every offset moves toward the chain's own (its best supported
// candidate's: chain_support.comp) by at most kHealPx a frame, modulo the texture's period, so
// the texture becomes continuous without any part sliding fast. A chain with no match at all
// starts at its head with s = 0. So a stroke that stays put on the screen
// keeps its texture on the paper, and a still picture keeps its s bit for bit.
layout(local_size_x = 64) in;

#include "chain_common.glsl"
#include "chain_history.glsl"

layout(std430, binding = 3) readonly buffer Nodes {
    ChainNode nodes[];
};
layout(std430, binding = 6) readonly buffer Heads {
    ChainHead heads[];
};
layout(std430, binding = 7) readonly buffer Votes {
    ChainVote votes[];
};
layout(std430, binding = 9) writeonly buffer Strokes {
    StrokeRecord strokes[];
};
#include "chain_offsets.glsl"

const float kHealPx = 0.25;
// Offsets this close to the chain's are the stroke's own stretch on the screen, not a seam: they
// stay, so a stroke's texture does not creep.
const float kSeamPx = 1.0;

// A distance along a chain, forward: on a closed chain one that runs backward over the head is
// the rest of the loop.
float round_the_loop(float distance, uint flags, float loop) {
    return (flags & kClosed) != 0u && distance < 0.0 ? distance + loop : distance;
}
const float kOffsetSteps = 1024.0;

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    uint count = node_count();
    for (uint n = gl_GlobalInvocationID.x; n < count; n += stride) {
        ChainNode node = nodes[n];
        uint flags = node.link.z;
        if ((flags & kDrawn) == 0u) {
            strokes[n] = StrokeRecord(vec4(0.0), vec4(0.0), vec4(0.0), uvec4(flags, node.link.w, kNone, kNone));
            continue;
        }
        uint head = node.link.w;
        float length_px = uintBitsToFloat(heads[head].sums.x);
        uvec4 sums = heads[head].sums;
        float chain_direction = sums.y + sums.z == 0u ? 1.0 : (sums.y >= sums.z ? 1.0 : -1.0);
        // The direction s runs along this node: its match's, else its nearest matched
        // neighbour's along the chain, else the chain's. Where two strokes of the last frame
        // whose s ran opposite ways joined, each part keeps its own.
        uint before = node.near.x, twin_near = nodes[n ^ 1u].near.x;
        uint after = twin_near == kNone ? kNone : twin_near ^ 1u;  // the twin copy's nearest before its twin
        float direction = chain_direction;
        if (votes[n].vote.y != 0.0) {
            direction = votes[n].vote.y;
        } else if (before != kNone && (after == kNone || round_the_loop(match_arc(n) - match_arc(before), flags, length_px) <=
                                                             round_the_loop(match_arc(after) - match_arc(n), flags, length_px))) {
            direction = votes[before].vote.y;
        } else if (after != kNone) {
            direction = votes[after].vote.y;
        }

        // The chain's offset: its best supported candidate's (none: a new chain, 0).
        float chain_offset = 0.0;
        uint best_support = 0u;
        for (int k = 0; k < 4; ++k) {
            float candidate;
            if (offset_of(heads[head].candidates[k], chain_direction, candidate) && heads[head].support[k] > best_support) {
                best_support = heads[head].support[k];
                chain_offset = candidate;
            }
        }
        float own_offset, before_offset, after_offset;
        float offset = direction == chain_direction ? chain_offset : 0.0;
        bool has_before = offset_of(before, direction, before_offset);
        bool has_after = offset_of(after, direction, after_offset);
        // On a closed chain the nearest matched nodes may lie across the head (the seam of the
        // arc length): measured round the loop, their arc is a loop's length off and so is the
        // offset they ask for.
        float here = match_arc(n), a = has_before ? match_arc(before) : here, b = has_after ? match_arc(after) : here;
        if ((flags & kClosed) != 0u) {
            if (has_before && a > here) {
                a -= length_px;
                before_offset += direction * length_px;
            }
            if (has_after && b < here) {
                b += length_px;
                after_offset -= direction * length_px;
            }
        }
        if (offset_of(n, direction, own_offset)) {
            offset = own_offset;
        } else if (has_before && has_after) {
            if (b > a && abs(after_offset - before_offset) <= 0.25 * (b - a) + 1.0)
                offset = mix(before_offset, after_offset, clamp((here - a) / (b - a), 0.0, 1.0));
            else
                offset = here - a <= b - here ? before_offset : after_offset;
        } else if (has_before) {
            offset = before_offset;
        } else if (has_after) {
            offset = after_offset;
        }
        // Seams heal while the picture moves (a still one stays as it is): the offset moves
        // toward the chain's by at most kHealPx a frame, to the nearest value that differs from
        // it by whole texture periods (the same texture).
        if (direction == chain_direction && chain.still == 0) {
            float gap = chain_offset - offset;
            gap -= chain.stroke_period * round(gap / chain.stroke_period);
            if (abs(gap) > kSeamPx) offset += clamp(gap, -kHealPx, kHealPx);
        }
        // On a grid of 1/1024 px: a still picture's offsets, read back through a match with
        // rounding errors far below the step, land on the same value, so its s stays bit for bit.
        offset = round(offset * kOffsetSteps) / kOffsetSteps;
        float s_start = offset + direction * node.rank.y;
        strokes[n] = StrokeRecord(node.ends, vec4(s_start, s_start + direction * node.rank.x, length_px, node.rank.y),
                                  vec4(0.0, direction, 0.0, chain.stroke_period),
                                  uvec4(flags, head, node.link.x, node.link.y));
    }
}
