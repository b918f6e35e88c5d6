// Whether a stroke point is seen: its window depth against the frame's depth so far (a copy,
// bound as u_depth) at the point's own pixel. The fill is pushed back by its polygon offset, so
// a point on the surface passes, and one behind an occluder does not. Needs chain_block.glsl.
layout(binding = 0) uniform sampler2D u_depth;

bool seen(vec2 window_px, float depth) {
    if (chain.has_depth == 0) return true;
    ivec2 size = textureSize(u_depth, 0);
    ivec2 pixel = clamp(ivec2(floor(window_px - chain.viewport_origin)), ivec2(0), size - 1);
    return depth <= texelFetch(u_depth, pixel, 0).r + chain.depth_tolerance;
}
