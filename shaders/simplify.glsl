// Shape simplification (inkview --simplify S): the shading normal blended from the surface's own
// toward the baked smoothed normals (the SNRM section), shared by blend_normals.comp, which
// rewrites the drawn vertices' normals with it (so the fill, the shadow stroke, the smooth
// silhouette, hatch and marks all shade with the same normal, and still agree exactly), and by
// fin_rule.glsl, whose silhouette drop rule asks where the smoothed surface faces.
//
// Levels: 0 is the surface's own normal, level k >= 1 the k-th SNRM scale (finest first). S in
// [0, 1] runs through them evenly: S * levels between levels floor and floor + 1, blended
// linearly and renormalized; S = 0 is the paper's exact shading, S = 1 the coarsest scale.
//
// The including shader declares `smoothed_words[]` (a readonly buffer of SNRM words, level by
// level, `count` elements a level) before including this file, and passes S and the number of
// levels from its own uniform block (blend_block.glsl, fin_block.glsl).

// emesh::decode_octahedral's steps (format/octahedral.cpp).
vec3 decode_octahedral(uint word) {
    vec2 e = unpackSnorm2x16(word);
    float z = 1.0 - abs(e.x) - abs(e.y);
    if (z < 0.0) {
        vec2 folded = (1.0 - abs(e.yx)) * vec2(e.x < 0.0 ? -1.0 : 1.0, e.y < 0.0 ? -1.0 : 1.0);
        e = folded;
    }
    return normalize(vec3(e, z));
}

// The normal at simplification `amount` (S) of element `index` (of `count` per level), whose own
// normal is `own`, over `levels` levels (0: nothing to blend).
vec3 simplified_normal(vec3 own, uint index, uint count, float amount, uint levels) {
    if (levels == 0u || amount <= 0.0) return own;
    float position = clamp(amount, 0.0, 1.0) * float(levels);
    uint lower = min(uint(floor(position)), levels - 1u);
    float t = position - float(lower);
    vec3 a = lower == 0u ? own : decode_octahedral(smoothed_words[(lower - 1u) * count + index]);
    vec3 b = decode_octahedral(smoothed_words[lower * count + index]);
    vec3 n = mix(a, b, t);
    // Opposite normals (a thin sheet) blend to nothing at some t: keep the nearer one there.
    float len = length(n);
    return len > 1e-4 ? n / len : (t < 0.5 ? a : b);
}
