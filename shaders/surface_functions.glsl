// The per-vertex functions whose zero sets are drawn, shared by the fill (fill.vert) and the
// stroke extraction (contour_extract.comp), so the black region and the shadow stroke come from
// the same numbers: the fill interpolates them linearly across each triangle and thresholds at
// 0, the extraction finds where the same linear interpolation crosses 0 on each edge.
//
//   shadow      f = n.l - alpha + ragged(p)   (Brown's cutoff; ragged noise fixed to the surface)
//   silhouette  g = n.v, v = normalize(eye - p), or the view direction under ortho
//               (Hertzmann & Zorin 2000)
//
// ragged(p) is 3D gradient noise of the object-space position (three octaves, fixed lattice
// hash, so every run and every view gives the same zigzag), scaled by --ragged AMOUNT,SCALE.

#include "frame_block.glsl"

// Integer lattice hash (a few rounds of multiply-xorshift): only the bits matter, and the same
// integers give the same gradient on every GL.
uint lattice_hash(ivec3 cell) {
    uvec3 q = uvec3(cell) * uvec3(1597334673u, 3812015801u, 2798796415u);
    uint h = (q.x ^ q.y ^ q.z) * 1597334673u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    return h;
}

// One of 12 edge-midpoint directions of a cube (Perlin's improved set).
vec3 lattice_gradient(ivec3 cell) {
    uint h = lattice_hash(cell) % 12u;
    float a = (h & 1u) != 0u ? -1.0 : 1.0;
    float b = (h & 2u) != 0u ? -1.0 : 1.0;
    if (h < 4u) return vec3(a, b, 0.0);
    if (h < 8u) return vec3(a, 0.0, b);
    return vec3(0.0, a, b);
}

// Gradient noise in about [-1, 1], C2 (quintic fade), zero on the lattice points.
float gradient_noise(vec3 p) {
    vec3 cell = floor(p);
    vec3 f = p - cell;
    vec3 w = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
    ivec3 c = ivec3(cell);
    float n000 = dot(lattice_gradient(c + ivec3(0, 0, 0)), f - vec3(0, 0, 0));
    float n100 = dot(lattice_gradient(c + ivec3(1, 0, 0)), f - vec3(1, 0, 0));
    float n010 = dot(lattice_gradient(c + ivec3(0, 1, 0)), f - vec3(0, 1, 0));
    float n110 = dot(lattice_gradient(c + ivec3(1, 1, 0)), f - vec3(1, 1, 0));
    float n001 = dot(lattice_gradient(c + ivec3(0, 0, 1)), f - vec3(0, 0, 1));
    float n101 = dot(lattice_gradient(c + ivec3(1, 0, 1)), f - vec3(1, 0, 1));
    float n011 = dot(lattice_gradient(c + ivec3(0, 1, 1)), f - vec3(0, 1, 1));
    float n111 = dot(lattice_gradient(c + ivec3(1, 1, 1)), f - vec3(1, 1, 1));
    float x00 = mix(n000, n100, w.x), x10 = mix(n010, n110, w.x);
    float x01 = mix(n001, n101, w.x), x11 = mix(n011, n111, w.x);
    return mix(mix(x00, x10, w.y), mix(x01, x11, w.y), w.z);
}

// The terminator's displacement at an object-space point. Octaves at 1, 2.3 and 5.1 times the
// base frequency (not powers of two, so their lattices do not line up): big lobes with a
// sharper zigzag on them, as a brush would do it.
float ragged_offset(vec3 object_position) {
    if (frame.ragged_amount == 0.0) return 0.0;
    vec3 p = object_position * frame.ragged_frequency;
    float n = gradient_noise(p) + 0.5 * gradient_noise(2.3 * p + vec3(17.1, 3.7, 9.2)) +
              0.25 * gradient_noise(5.1 * p + vec3(5.3, 31.9, 11.4));
    return frame.ragged_amount * n;
}

// Brown's intensity and its cutoff: lit where shadow_function >= 0.
float shadow_function(float intensity, vec3 object_position, float alpha) {
    return intensity - alpha + ragged_offset(object_position);
}
