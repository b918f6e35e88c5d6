#version 450 core
// Brown's thresholded shading: i = n.l; black below the cutoff alpha, else the narrow gradient
// ((i / 2)^2 + 0.75) * white, from 0.75 at i = 0 to 1 at i = 1. i and the ragged offset are
// per-vertex values interpolated linearly, so the black region is the zero set of the same
// piecewise-linear function the shadow stroke follows (contour_extract.comp), not a per-pixel
// normal's, which would disagree with the stroke on a coarse mesh.

in float v_intensity;
in float v_ragged;

#include "frame_block.glsl"
#include "fill_block.glsl"

layout(location = 0) out vec4 out_color;

void main() {
    // The inside of an open mesh is lit as its other side. A closed mesh shows back faces only
    // in slivers at its silhouette, where they are the outside seen edge-on: flipping them
    // there would put lit specks on the rim of a black region.
    float i = (fill.two_sided != 0 && !gl_FrontFacing) ? -v_intensity : v_intensity;
    float f = i - frame.alpha + v_ragged;
    float half_i = 0.5 * i;
    float lit = half_i * half_i + 0.75;
    float shade = f < 0.0 ? 0.0 : lit;
    // About one pixel of blend, so the shadow line is as smooth as the multisampled edges.
    if (frame.soft_edges != 0) shade = lit * clamp(f / max(fwidth(f), 1e-6) + 0.5, 0.0, 1.0);
    out_color = vec4(vec3(shade), 1.0);
}
