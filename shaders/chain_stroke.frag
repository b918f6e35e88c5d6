#version 450 core
// Ink for the chained strokes (chain_stroke.vert). Everything is measured from gl_FragCoord in
// pixels against the segment's flat ends, so two neighbours decide a pixel at their joint with
// the same numbers: one keeps it, the other drops it. The brush texture is read at s (arc length
// in pixels, carried from frame to frame), the width follows the brush's profile and pressure,
// and visibility is decided on the stroke's centre line, so a wide line is not eaten by the fill
// and a stroke that goes behind something ends where it goes behind.

#include "frame_block.glsl"
#include "chain_block.glsl"
#include "chain_structs.glsl"

#include "chain_visibility.glsl"
layout(binding = 2) uniform sampler2D u_stroke;  // red: ink density

flat in vec4 v_ends;
flat in vec4 v_param;
flat in vec4 v_joins;
flat in vec2 v_depths;
flat in uint v_flags;
flat in float v_period;
flat in vec2 v_direction;

layout(location = 0) out vec4 out_color;


float pressure(float s) {
    float x = s / chain.taper_period;
    float cell = floor(x);
    float f = x - cell;
    float h0 = fract(sin(cell * 12.9898) * 43758.5453);
    float h1 = fract(sin((cell + 1.0) * 12.9898) * 43758.5453);
    return mix(h0, h1, f * f * (3.0 - 2.0 * f));
}

// The brush: a point at an open stroke's ends rising to the full width, pressed harder and
// lighter along s; --line-taper 0 is a constant width.
float half_width_at(float arc, float s, bool open) {
    float from_end = open ? min(arc, v_param.z - arc) : 1e30;
    float profile = sqrt(clamp(from_end / chain.end_taper_px, 0.0, 1.0));
    return chain.half_width * (1.0 - chain.taper * (1.0 - profile)) * (1.0 - 0.5 * chain.taper * pressure(s));
}

void main() {
    vec2 q = gl_FragCoord.xy;
    vec2 a = v_ends.xy, b = v_ends.zw;
    vec2 d = b - a;
    vec2 along_dir = v_direction;
    float len = max(dot(d, along_dir), 0.0);  // the node's extent along its direction
    vec2 across_dir = vec2(-along_dir.y, along_dir.x);
    float along = dot(q - a, along_dir);
    float across = dot(q - a, across_dir);
    bool open_start = v_joins.xy == vec2(0.0), open_end = v_joins.zw == vec2(0.0);
    bool open_chain = (v_flags & kClosed) == 0u;

    float t = len > 0.0 ? clamp(along / len, 0.0, 1.0) : 0.0;
    float arc = v_param.w + t * length(d);
    float s = mix(v_param.x, v_param.y, t);
    float half_width = max(half_width_at(arc, s, open_chain), 1e-3);
    // Sampled before any discard: implicit derivatives need the whole 2x2 quad.
    vec2 uv = vec2(s / v_period, 0.5 + 0.5 * clamp(across / half_width, -1.0, 1.0));
    float ink = texture(u_stroke, uv).r;

    // Past a joint the neighbour draws; past an open end only the cap.
    float beyond = 0.0;
    if (along < 0.0) {
        if (open_start) beyond = -along;
        else if (dot(q - a, v_joins.xy) < 0.0 || abs(dot(q - a, vec2(-v_joins.y, v_joins.x))) > kBevelHalfWidths * chain.half_width) discard;
    }
    if (along > len) {
        if (open_end) beyond = along - len;
        else if (dot(q - b, v_joins.zw) >= 0.0 || abs(dot(q - b, vec2(-v_joins.w, v_joins.z))) > kBevelHalfWidths * chain.half_width) discard;
    }
    if (along >= 0.0 && !open_start && dot(q - a, v_joins.xy) < 0.0) discard;
    if (along <= len && !open_end && dot(q - b, v_joins.zw) >= 0.0) discard;


    // Visibility on the centre line: where only one end is seen, at the centre point's pixel.
    bool seen_start = (v_flags & kSeenStart) != 0u, seen_end = (v_flags & kSeenEnd) != 0u;
    if (seen_start != seen_end) {
        vec2 centre = a + t * d;
        if (!seen(centre, mix(v_depths.x, v_depths.y, t))) discard;
    }

    float inside = beyond > 0.0 ? half_width - length(vec2(beyond, across)) : half_width - abs(across);
    if (chain.count_ink != 0) {  // test seam (StrokeChains): the band alone, a quarter per fragment
        if (inside < 0.0) discard;
        out_color = vec4(0.25, 0.25, 0.25, 1.0);
    } else if (frame.soft_edges == 0) {
        if (inside < 0.0 || ink < 0.5) discard;
        out_color = vec4(frame.ink, 1.0);
    } else {
        float coverage = clamp(inside + 0.5, 0.0, 1.0) *
                         clamp((ink - 0.5) / max(fwidth(ink), 1e-4) + 0.5, 0.0, 1.0);
        if (coverage <= 0.0) discard;
        out_color = vec4(frame.ink, coverage);
    }
}
