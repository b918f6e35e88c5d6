#version 450 core
// A mark's ink: one of a few procedural pen shapes, chosen and varied by the seed's id and phase
// (so a mark looks the same from every view), drawn as a distance to a center line with a hard
// threshold, pure black like the other strokes. Shapes are in units of half the mark's size,
// x along the field's direction on screen, y across it.

#include "frame_block.glsl"
#include "marks_block.glsl"

flat in uint v_id;
flat in float v_phase;
flat in float v_scale;
noperspective in vec2 v_local;

layout(location = 0) out vec4 out_color;

float segment_distance(vec2 q, vec2 a, vec2 b) {
    vec2 ab = b - a;
    float t = clamp(dot(q - a, ab) / dot(ab, ab), 0.0, 1.0);
    return length(q - a - t * ab);
}

// The pen's half width at t in [0, 1] along a stroke: full in the middle, a point at both ends,
// as a quick flick of a brush.
float taper(float t) {
    return sqrt(max(1.0 - (2.0 * t - 1.0) * (2.0 * t - 1.0), 0.0));
}

void main() {
    if (v_scale <= 0.0) discard;
    float half_size = 0.5 * marks.size_px;
    // Smaller toward the silhouette; the phase varies the length a little, mark to mark.
    float grow = v_scale * mix(0.75, 1.0, v_phase);
    vec2 q = v_local / grow;
    if (fract(v_phase * 7.0) < 0.5) q.y = -q.y;  // half the marks mirrored across the field
    float pen = max(0.9, 0.12 * marks.size_px) / (half_size * grow);  // half width, shape units
    uint shape = (v_id * 2654435761u >> 16) % 3u;

    float inside;
    if (shape == 0u) {
        // A short stroke along the field.
        float t = clamp((q.x + 0.8) / 1.6, 0.0, 1.0);
        inside = pen * (0.3 + 0.7 * taper(t)) - segment_distance(q, vec2(-0.8, 0.0), vec2(0.8, 0.0));
    } else if (shape == 1u) {
        // A tick: a short down stroke and a longer flick up, meeting at a corner.
        vec2 a = vec2(-0.55, 0.15), corner = vec2(-0.2, -0.3), b = vec2(0.65, 0.45);
        float d = min(segment_distance(q, a, corner), segment_distance(q, corner, b));
        inside = pen - d;
    } else {
        // A scale-like arc bulging across the field: part of a circle below the mark's center.
        vec2 center = vec2(0.0, -0.9);
        float radius = 1.15;
        vec2 r = q - center;
        float angle = atan(r.x, r.y);  // 0 straight up, across the field
        float span = 0.62;
        float t = clamp(angle / (2.0 * span) + 0.5, 0.0, 1.0);
        vec2 nearest = center + radius * vec2(sin(clamp(angle, -span, span)), cos(clamp(angle, -span, span)));
        inside = pen * (0.35 + 0.65 * taper(t)) - length(q - nearest);
    }
    if (inside < 0.0) discard;
    out_color = vec4(frame.ink, 1.0);
}
