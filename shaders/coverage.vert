#version 450 core
// The model's coverage of the picture (coverage_mask.h): its triangles, nothing else.

layout(location = 0) in vec3 a_position;

#include "frame_block.glsl"

void main() { gl_Position = frame.view_projection * vec4(a_position, 1.0); }
