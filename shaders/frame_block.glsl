// What every pass of one frame reads alike: the camera, the light and the look's shared numbers.
// runtime/uniform_blocks.h's FrameBlock is the same layout in C++; the frame drawer uploads it
// once a frame (tests/render/uniform_blocks_test.cpp checks that the two agree).
#ifndef INKFIN_FRAME_BLOCK_GLSL
#define INKFIN_FRAME_BLOCK_GLSL
#include "uniform_bindings.glsl"

layout(std140, binding = INKFIN_FRAME_BLOCK) uniform FrameBlock {
    mat4 view_projection;
    vec3 eye;               // world position of the camera (perspective)
    int ortho;
    vec3 toward_viewer;     // world direction to the camera (ortho)
    float alpha;            // the fill's shadow cutoff
    vec3 light_world;       // unit, toward the light
    float ragged_amount;    // surface_functions.glsl: 0, the clean terminator
    vec3 camera_right;      // world direction of the screen's x
    float ragged_frequency; // 1 / (SCALE * model radius)
    vec3 ink;
    int soft_edges;         // multisampling: edges as coverage, the shadow line blended
    vec2 viewport;          // pixels
} frame;

#endif
