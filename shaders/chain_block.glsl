// The chain stage's uniforms (runtime/stroke_chains.*), one block for its compute shaders and
// its two draws; runtime/uniform_blocks.h's ChainBlock in C++.
#ifndef INKFIN_CHAIN_BLOCK_GLSL
#define INKFIN_CHAIN_BLOCK_GLSL
#include "uniform_bindings.glsl"

layout(std140, binding = INKFIN_CHAIN_BLOCK) uniform ChainBlock {
    vec2 viewport_origin;   // window pixels of the picture's lower left corner (gl_FragCoord's frame)
    float min_stroke;       // chains shorter than this many pixels are not drawn
    float half_width;       // pixels
    float stroke_period;    // pixels of s per brush texture repeat
    float taper;            // 0..1: how much the width follows the brush profile and pressure
    float taper_period;     // pixels of s per pressure variation
    float depth_tolerance;  // window depth a stroke point may lie behind the surface and be seen
    uint capacity;          // segments the buffers hold
    int has_previous;       // the previous frame's strokes (records and ids) can be read
    int has_depth;          // the depth copy is bound (else every point is visible)
    float end_taper_px;     // pixels over which an open stroke's width rises from its point
    int still;              // the camera and the pose are the last frame's: nothing moves
    int count_ink;          // test seam: each stroke fragment takes a quarter off the target
} chain;

#endif
