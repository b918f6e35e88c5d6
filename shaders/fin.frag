#version 450 core
// Ink for every fin mode. The quad runs half a width past both ends of the edge; there only
// the disk around the end point is kept (a round cap), so joints are round and gap-free. The
// brush texture decides, by a hard threshold, which pixels get ink: strokes are pure black
// (Mignola's ink has no gray) and the picture is the same on every run. With multisampling
// the same edges are given as coverage instead (alpha to coverage), about a pixel wide.

#include "frame_block.glsl"
#include "fin_block.glsl"

layout(binding = 0) uniform sampler2D u_stroke;  // red: ink density

noperspective in vec2 v_stroke_px;
flat in float v_length_px;
flat in vec2 v_u_frame;

layout(location = 0) out vec4 out_color;

void main() {
    float along = v_stroke_px.x;
    float across = v_stroke_px.y;
    // Sampled before any discard: implicit derivatives need the whole 2x2 quad.
    vec2 uv = vec2((v_u_frame.x + v_u_frame.y * along) / fins.stroke_period,
                   0.5 + 0.5 * v_u_frame.y * across / fins.half_width);
    float ink = texture(u_stroke, uv).r;
    float beyond = max(-along, along - v_length_px);
    // Pixels inside the round cap's edge (positive inside); the straight part is all inside.
    float cap_inside = beyond > 0.0 ? fins.half_width - length(vec2(beyond, across)) : fins.half_width;
    if (frame.soft_edges == 0) {
        if (cap_inside < 0.0 || ink < 0.5) discard;
        out_color = vec4(frame.ink, 1.0);
    } else {
        float coverage = clamp(cap_inside + 0.5, 0.0, 1.0) *
                         clamp((ink - 0.5) / max(fwidth(ink), 1e-4) + 0.5, 0.0, 1.0);
        if (coverage <= 0.0) discard;
        out_color = vec4(frame.ink, coverage);
    }
}
