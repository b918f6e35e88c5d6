#version 450 core
// The marks pass: one screen-space quad per baked seed (SEED), six vertices per seed from
// gl_VertexID, no vertex buffers. The seed's point, normal, field direction and curvature are the
// barycentric combination of its triangle's vertices (VERT, FELD), so a mark stays on the same
// surface point as the camera moves; the quad is flat on the screen at that point's depth, so it
// can never cut into the geometry, and is oriented along the field's projection.
//
// A mark that is not kept (wrong place for the style, or thinned out by screen density) gets
// vertices outside the clip volume, so it costs no fragments.

#include "frame_block.glsl"
#include "marks_block.glsl"

// The file's records as plain words (std430 float/uint arrays), the strides of format/emesh.h.
layout(std430, binding = 0) readonly buffer VertexBuffer { float vertex_words[]; };   // 6 per vertex
layout(std430, binding = 1) readonly buffer TriangleBuffer { uint triangle_words[]; };  // 3 per triangle
layout(std430, binding = 6) readonly buffer SeedBuffer { uint seed_words[]; };      // 6 per seed
layout(std430, binding = 7) readonly buffer FieldBuffer { float field_words[]; };   // 8 per vertex

flat out uint v_id;
flat out float v_phase;
flat out float v_scale;        // 0..1: shrinks toward the silhouette
noperspective out vec2 v_local; // -1..1 across the quad: x along the field, y across it

const vec4 kNotDrawn = vec4(0.0, 0.0, 2.0, 1.0);
const vec2 kCorners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
// How many marks' areas of screen a kept mark claims: 1 would pack them edge to edge.
const float kScreenAreaPerMark = 3.0;

// A hash of the id alone (Wang-style integer mix), uniform in [0, 1): the same mark is kept or
// thinned out, and looks the same, from every view.
float id_hash(uint x) {
    x = (x ^ 61u) ^ (x >> 16);
    x *= 9u;
    x ^= x >> 4;
    x *= 0x27d4eb2du;
    x ^= x >> 15;
    return float(x >> 8) * (1.0 / 16777216.0);
}

vec3 vertex_position(uint v) { return vec3(vertex_words[6u * v], vertex_words[6u * v + 1u], vertex_words[6u * v + 2u]); }
vec3 vertex_normal(uint v) { return vec3(vertex_words[6u * v + 3u], vertex_words[6u * v + 4u], vertex_words[6u * v + 5u]); }
vec3 field_direction(uint v) { return vec3(field_words[8u * v], field_words[8u * v + 1u], field_words[8u * v + 2u]); }
float field_k1(uint v) { return field_words[8u * v + 3u]; }

void not_drawn() {
    gl_Position = kNotDrawn;
    v_id = 0u;
    v_phase = 0.0;
    v_scale = 0.0;
    v_local = vec2(0.0);
}

void main() {
    uint seed = uint(gl_VertexID) / 6u;
    uint face = seed_words[6u * seed];
    uint id = seed_words[6u * seed + 1u];
    vec3 b = vec3(uintBitsToFloat(seed_words[6u * seed + 2u]), uintBitsToFloat(seed_words[6u * seed + 3u]),
                  uintBitsToFloat(seed_words[6u * seed + 4u]));
    float phase = uintBitsToFloat(seed_words[6u * seed + 5u]);
    uvec3 t = uvec3(triangle_words[3u * face], triangle_words[3u * face + 1u], triangle_words[3u * face + 2u]);

    vec3 p = b.x * vertex_position(t.x) + b.y * vertex_position(t.y) + b.z * vertex_position(t.z);
    vec3 n = normalize(b.x * vertex_normal(t.x) + b.y * vertex_normal(t.y) + b.z * vertex_normal(t.z));
    // A direction field is defined up to sign: turn the corners' directions to agree with the
    // first before blending, or opposite ones would cancel.
    vec3 d0 = field_direction(t.x), d1 = field_direction(t.y), d2 = field_direction(t.z);
    d1 *= dot(d0, d1) < 0.0 ? -1.0 : 1.0;
    d2 *= dot(d0, d2) < 0.0 ? -1.0 : 1.0;
    vec3 d = b.x * d0 + b.y * d1 + b.z * d2;
    float k1 = b.x * field_k1(t.x) + b.y * field_k1(t.y) + b.z * field_k1(t.z);

    vec3 to_viewer = frame.ortho != 0 ? frame.toward_viewer : normalize(frame.eye - p);
    float n_dot_v = dot(n, to_viewer);
    float f = dot(n, frame.light_world) - frame.alpha;
    bool near_terminator = f > 0.0 && f < marks.band;
    bool curved = f > 0.0 && abs(k1) * marks.radius > marks.curvature;
    vec4 c = frame.view_projection * vec4(p, 1.0);
    if (n_dot_v <= 0.0 || !(near_terminator || curved) || c.w <= 0.0) {
        not_drawn();
        return;
    }

    // Screen-space density: the seed's patch of surface covers area_per_seed * |n.v| world units,
    // times (pixels per world unit)^2 at this depth. Keep a fraction of the seeds so that a kept
    // mark has kScreenAreaPerMark marks' areas of screen to itself, at any zoom.
    vec2 half_viewport = 0.5 * frame.viewport;
    vec4 c_right = frame.view_projection * vec4(p + marks.radius * 1e-2 * frame.camera_right, 1.0);
    float px_per_unit = length(c_right.xy / c_right.w - c.xy / c.w) * half_viewport.x / (marks.radius * 1e-2);
    float seed_px = marks.area_per_seed * n_dot_v * px_per_unit * px_per_unit;
    float keep = seed_px / (kScreenAreaPerMark * marks.size_px * marks.size_px);
    if (id_hash(id) >= keep) {
        not_drawn();
        return;
    }

    // The field's direction on screen; along the screen's x when it points at the viewer.
    vec4 c_ahead = frame.view_projection * vec4(p + marks.radius * 1e-2 * normalize(d + 1e-12), 1.0);
    vec2 along = c_ahead.xy / c_ahead.w - c.xy / c.w;
    along *= half_viewport;
    along = length(along) > 1e-6 ? normalize(along) : vec2(1.0, 0.0);
    vec2 across = vec2(-along.y, along.x);

    vec2 corner = kCorners[gl_VertexID % 6];
    vec2 offset_px = 0.5 * marks.size_px * (corner.x * along + corner.y * across);
    gl_Position = c + vec4(offset_px / half_viewport * c.w, 0.0, 0.0);
    gl_Position.z -= marks.depth_bias * gl_Position.w;
    v_id = id;
    v_phase = phase;
    v_scale = smoothstep(0.05, 0.45, n_dot_v);
    v_local = corner;
}
