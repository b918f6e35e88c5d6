#version 450 core
// The picture the next frame's vote reads (chain_vote.comp): each drawn, seen node's centre line
// as a one-pixel line, carrying its stroke record's index. Two vertices per segment.

#include "frame_block.glsl"
#include "chain_block.glsl"
#include "chain_structs.glsl"

layout(std430, binding = 9) readonly buffer Strokes {
    StrokeRecord strokes[];
};

flat out uint v_record;

void main() {
    uint n = 2u * uint(gl_VertexID / 2);
    if ((strokes[n].info.x & kCanonical) == 0u) n += 1u;
    StrokeRecord r = strokes[n];
    v_record = n + 1u;
    uint needed = kDrawn | kSeenStart | kSeenEnd;
    if ((r.info.x & needed) != needed) {
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
        return;
    }
    vec2 px = (gl_VertexID & 1) == 0 ? r.ends.xy : r.ends.zw;
    gl_Position = vec4((px - chain.viewport_origin) / frame.viewport * 2.0 - 1.0, 0.0, 1.0);
}
