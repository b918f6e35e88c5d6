// A node's match in the last frame's strokes (Kalnins et al. 2003 carry a stroke's
// parameterization by sampling the previous frame's strokes): the nearest last-frame stroke
// pixel within kMatchRadius of the node's start, through the ids picture (chain_ids.frag), and
// the s that stroke had at the nearest point of its segment. The start, not the middle: a node
// too short to have drawn a pixel of its own finds its neighbour, whose end is its start, and
// s there is exactly its own (chain_joints.comp made s one value at each joint). Needs
// chain_history.glsl.
const float kMatchRadius = 2.0;  // pixels: the issue's "within 2 px"

ChainVote match_in_history(vec2 a, vec2 b) {
    vec2 at = a;
    ivec2 centre = ivec2(floor(at - chain.viewport_origin));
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
            float t = pl2 > 0.0 ? clamp(dot(at - p.ends.xy, pd) / pl2, 0.0, 1.0) : 0.0;
            // The node itself, where it lay exactly in the last frame (a still camera), is the
            // best match even where another stroke's line was drawn over its pixels.
            float d = p.ends == vec4(a, b) ? -1.0 : distance(at, p.ends.xy + t * pd);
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
    return ChainVote(vec4(p.param.x + along * s_change, turn > 0.0 ? 1.0 : -1.0, max(best, 0.0), uintBitsToFloat(match)));
}
