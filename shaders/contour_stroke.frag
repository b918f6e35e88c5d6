#version 450 core
// Ink for the surface strokes (shadow boundary, smooth silhouette). The width may vary along the
// segment (--line-taper) and the ends are round caps of the local width. The brush texture is
// sampled at the continuous stroke parameter u, and a hard threshold keeps the ink pure black
// (so a stroke crossing a black region merges into it; over the light it keeps its texture), and
// the picture the same on every run. With multisampling, edges become coverage instead.

#include "frame_block.glsl"
#include "contour_block.glsl"

layout(binding = 0) uniform sampler2D u_stroke;  // red: ink density

noperspective in vec2 v_stroke_px;
flat in float v_length_px;
flat in vec2 v_u_ends;
flat in vec2 v_half_widths;
flat in vec2 v_extension;  // solid ink beyond the width on the + and the - side (see the .vert)

layout(location = 0) out vec4 out_color;

void main() {
    float along = v_stroke_px.x;
    float across = v_stroke_px.y;
    float t = v_length_px > 1e-6 ? along / v_length_px : 0.0;
    float half_width = max(mix(v_half_widths.x, v_half_widths.y, clamp(t, 0.0, 1.0)), 1e-3);
    float u = mix(v_u_ends.x, v_u_ends.y, t);
    // Sampled before any discard: implicit derivatives need the whole 2x2 quad.
    vec2 uv = vec2(u / contour.stroke_period, 0.5 + 0.5 * across / half_width);
    float ink = texture(u_stroke, uv).r;
    float beyond = max(-along, along - v_length_px);
    float extension = across > 0.0 ? v_extension.x : v_extension.y;
    if (beyond <= 0.0 && abs(across) > half_width && extension > 0.0) ink = 1.0;
    // Positive inside: the round cap past the ends, the band of the local width between them.
    float inside = beyond > 0.0 ? half_width - length(vec2(beyond, across))
                                : half_width + extension - abs(across);
    if (frame.soft_edges == 0) {
        if (inside < 0.0 || ink < 0.5) discard;
        out_color = vec4(frame.ink, 1.0);
    } else {
        float coverage = clamp(inside + 0.5, 0.0, 1.0) *
                         clamp((ink - 0.5) / max(fwidth(ink), 1e-4) + 0.5, 0.0, 1.0);
        if (coverage <= 0.0) discard;
        out_color = vec4(frame.ink, coverage);
    }
}
