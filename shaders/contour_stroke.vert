#version 450 core
// The extracted segments (contour_extract.comp) as screen-space stroke quads, six vertices per
// segment from gl_VertexID, drawn by glDrawArraysIndirect with the count the extraction wrote.
// Like the outline's fins: half a width to each side in pixels, extended half a width past both
// ends where contour_stroke.frag keeps a round cap, so consecutive segments join without notches.
//
// The stroke parameter u is the crossing point's angle about a fixed center (computed from the
// point alone, so the segments meeting at a joint agree on it), times the model's radius in
// pixels: about arc length on a round shape, and continuous along a chain except at the one
// joint per loop where the angle wraps.

#include "frame_block.glsl"
#include "contour_block.glsl"

#include "contour_segment.glsl"
layout(std430, binding = 2) readonly buffer SegmentBuffer {
    Segment segments[];
};

noperspective out vec2 v_stroke_px;  // along the segment from a, across it from its center line
flat out float v_length_px;
flat out vec2 v_u_ends;              // u at a and at b, pixels
flat out vec2 v_half_widths;         // half the width at a and at b, pixels
flat out vec2 v_extension;           // solid ink beyond the width on the + and the - side, pixels

const vec4 kNotDrawn = vec4(0.0, 0.0, 2.0, 1.0);
const int kCornerOfVertex[6] = int[6](3, 0, 2, 2, 0, 1);
const float kPi = 3.14159265358979;

// Smooth value noise in [0, 1] along u: the width of a brush pressed harder and lighter. A
// function of u alone, so segments meeting at a joint give it the same width.
float pressure(float u) {
    float x = u / contour.taper_period;
    float cell = floor(x);
    float f = x - cell;
    float h0 = fract(sin(cell * 12.9898) * 43758.5453);
    float h1 = fract(sin((cell + 1.0) * 12.9898) * 43758.5453);
    return mix(h0, h1, f * f * (3.0 - 2.0 * f));
}

float half_width_at(float u) {
    return contour.half_width * (1.0 - contour.taper * pressure(u));
}

void main() {
    // The extraction counts every segment it finds, also those a full buffer could not take:
    // past the capacity there is nothing to read (and nothing may be read).
    bool stored = uint(gl_VertexID / 6) < contour.capacity;
    Segment s = stored ? segments[gl_VertexID / 6] : Segment(vec4(0.0), vec4(0.0), uvec4(0u), uvec4(0u));
    int corner = kCornerOfVertex[gl_VertexID % 6];
    vec4 c0 = frame.view_projection * vec4(s.a.xyz, 1.0);
    vec4 c1 = frame.view_projection * vec4(s.b.xyz, 1.0);
    if (!stored || c0.w <= 0.0 || c1.w <= 0.0) {  // behind the eye: only with the camera inside the model
        gl_Position = kNotDrawn;
        v_stroke_px = vec2(0.0);
        v_length_px = 0.0;
        v_u_ends = vec2(0.0);
        v_half_widths = vec2(0.0);
        v_extension = vec2(0.0);
        return;
    }
    vec2 half_viewport = 0.5 * frame.viewport;
    vec2 s0 = c0.xy / c0.w * half_viewport;
    vec2 s1 = c1.xy / c1.w * half_viewport;
    vec2 d = s1 - s0;
    float len = length(d);
    vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 p = vec2(-dir.y, dir.x);

    float angle_a = s.a.w, angle_b = s.b.w;
    if (angle_b - angle_a > kPi) angle_b -= 2.0 * kPi;
    if (angle_a - angle_b > kPi) angle_b += 2.0 * kPi;
    v_u_ends = vec2(angle_a, angle_b) * contour.param_scale;
    // A line that ends on the mesh's boundary comes to a point there, as a brush lifted off.
    v_half_widths = vec2((s.info.x & 1u) != 0u ? 0.0 : half_width_at(s.a.w * contour.param_scale),
                         (s.info.x & 2u) != 0u ? 0.0 : half_width_at(s.b.w * contour.param_scale));

    // A silhouette on the curved surface lies off the flat mesh the fill draws, by up to a few
    // pixels on a coarse mesh; the stroke reaches over that gap in solid ink on the side where
    // the flat mesh is, so no paper shows between the line and the fill.
    vec2 a_lift_xy = unpackHalf2x16(s.info.y), mid = unpackHalf2x16(s.info.z), b_lift_yz = unpackHalf2x16(s.info.w);
    vec3 a_lift = vec3(a_lift_xy, mid.x), b_lift = vec3(mid.y, b_lift_yz);
    vec4 c0_flat = frame.view_projection * vec4(s.a.xyz - a_lift, 1.0);
    vec4 c1_flat = frame.view_projection * vec4(s.b.xyz - b_lift, 1.0);
    float gap_a = 0.0, gap_b = 0.0;
    if (c0_flat.w > 0.0 && c1_flat.w > 0.0) {
        gap_a = dot(c0_flat.xy / c0_flat.w * half_viewport - s0, p);
        gap_b = dot(c1_flat.xy / c1_flat.w * half_viewport - s1, p);
    }
    v_extension = vec2(max(max(gap_a, gap_b), 0.0), max(max(-gap_a, -gap_b), 0.0));

    bool at_b = corner == 1 || corner == 2;
    float side = corner < 2 ? 1.0 : -1.0;
    float reach = contour.half_width + (side > 0.0 ? v_extension.x : v_extension.y);
    vec4 c = at_b ? c1 : c0;
    vec2 offset_px = side * reach * p + contour.half_width * (at_b ? dir : -dir);
    gl_Position = c + vec4(offset_px / half_viewport * c.w, 0.0, 0.0);
    gl_Position.z -= contour.depth_bias * gl_Position.w;
    v_stroke_px = vec2(at_b ? len + contour.half_width : -contour.half_width, side * reach);
    v_length_px = len;
}
