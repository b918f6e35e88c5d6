#version 450 core
// Hatching: ink stripes running along the direction field, in the shadow and in a gray band
// above it, as if drawn with a marker. The stripes are the level sets of p . t (t across the
// field, p the object-space position), so they are fixed to the surface and do not swim as the
// camera moves. In the gray band the stripes thin out as the light grows; in the shadow the
// black is broken by thin paper gaps between the strokes.

in vec3 v_position;
in vec3 v_normal;
in vec3 v_tensor_diagonal;
in vec3 v_tensor_off;
in float v_intensity;
in float v_ragged;

#include "frame_block.glsl"
#include "hatch_block.glsl"

layout(location = 0) out vec4 out_color;

const float kCellStripes = 5.0;  // a phase cell's side, in stripe spacings

// The stripes' across direction from the interpolated tensor: its column with the largest
// diagonal is parallel to t where the tensor is one direction's, and one power step pulls a
// blend of directions toward the dominant one. The sign is arbitrary; the stripes do not care.
vec3 across_direction() {
    vec3 d = v_tensor_diagonal, o = v_tensor_off;
    mat3 T = mat3(vec3(d.x, o.x, o.y), vec3(o.x, d.y, o.z), vec3(o.y, o.z, d.z));
    vec3 column = d.x >= d.y && d.x >= d.z ? T[0] : (d.y >= d.z ? T[1] : T[2]);
    vec3 t = T * column;
    return length(t) > 1e-12 ? normalize(t) : vec3(1.0, 0.0, 0.0);
}

void main() {
    float i = (hatch.two_sided != 0 && !gl_FrontFacing) ? -v_intensity : v_intensity;
    float f = i - frame.alpha + v_ragged;
    if (f >= hatch.band) discard;
    // The stripe phase p . t only varies across the field where p is measured from a nearby
    // point (on a sphere about the origin p . t is 0 everywhere): so it is measured from the
    // center of the position's lattice cell, a few stripes wide, each cell with its own phase;
    // its seams look like the ends of overlapping marker strokes.
    vec3 across = across_direction();
    vec3 cell = floor(v_position * hatch.frequency / kCellStripes);
    vec3 cell_center = (cell + 0.5) * kCellStripes / hatch.frequency;
    float cell_phase = fract(sin(dot(cell, vec3(12.9898, 78.233, 37.719))) * 43758.5453);
    float stripe = dot(v_position - cell_center, across) * hatch.frequency + cell_phase;
    // 0 on a stripe's center line, 1 halfway between stripes (symmetric, so t's sign is free).
    float from_center = 2.0 * abs(fract(stripe) - 0.5);
    if (f < 0.0) {
        // The shadow: ink, but for short paper gaps between neighbouring strokes, broken along
        // the field at places that differ from gap to gap, as a marker leaves them.
        vec3 along = cross(across, normalize(v_normal));
        float gap_index = abs(floor(stripe + 0.5));  // t and -t number the gaps alike
        float offset = fract(sin(gap_index * 12.9898) * 43758.5453);
        bool paper = from_center > 0.86 && fract(abs(dot(v_position, along)) * hatch.frequency * 0.125 + offset) < 0.55;
        float half_i = 0.5 * i;
        out_color = paper ? vec4(vec3(half_i * half_i + 0.75), 1.0) : vec4(frame.ink, 1.0);
        return;
    }
    float coverage = 0.5 * (1.0 - f / hatch.band);
    if (from_center >= coverage) discard;
    out_color = vec4(frame.ink, 1.0);
}
