// A node's match in the last frame's strokes (Kalnins et al. 2003 carry a stroke's
// parameterization by sampling the previous frame's strokes): the nearest last-frame stroke
// pixel within kMatchRadius of the node's middle, through the ids picture (chain_ids.frag), and
// the s that stroke had at the nearest point of its segment. Needs chain_history.glsl.
const float kMatchRadius = 2.0;  // pixels: the issue's "within 2 px"

ChainVote match_in_history(vec2 a, vec2 b) {
    vec2 middle = 0.5 * (a + b);
    ivec2 centre = ivec2(floor(middle - chain.viewport_origin));
    ivec2 size = textureSize(u_previous_ids, 0);
    float best = kMatchRadius;
    uint match = kNone;
    float along = 0.0;
    for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
            ivec2 texel = centre + ivec2(dx, dy);
            if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, size))) continue;
            uint id = texelFetch(u_previous_ids, texel, 0).r;
            if (id == 0u) continue;
            StrokeRecord p = previous[id - 1u];
            vec2 pd = p.ends.zw - p.ends.xy;
            float pl2 = dot(pd, pd);
            float t = pl2 > 0.0 ? clamp(dot(middle - p.ends.xy, pd) / pl2, 0.0, 1.0) : 0.0;
            float d = distance(middle, p.ends.xy + t * pd);
            // Ties go to the lower record, so the match does not depend on the loop's order.
            if (d < best || (d == best && match != kNone && id - 1u < match)) {
                best = d;
                match = id - 1u;
                along = t;
            }
        }
    }
    if (match == kNone) return ChainVote(vec4(0.0));
    StrokeRecord p = previous[match];
    float s_change = p.param.y - p.param.x;
    float turn = dot(b - a, p.ends.zw - p.ends.xy) * s_change;
    if (turn == 0.0) return ChainVote(vec4(0.0));
    return ChainVote(vec4(p.param.x + along * s_change, turn > 0.0 ? 1.0 : -1.0, best, uintBitsToFloat(match)));
}
