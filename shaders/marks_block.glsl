// The marks pass's own uniforms (marks.vert, marks.frag), beside frame_block.glsl's;
// runtime/uniform_blocks.h's MarksBlock in C++.
#include "uniform_bindings.glsl"

layout(std140, binding = INKFIN_MARKS_BLOCK) uniform MarksBlock {
    float size_px;        // a mark's side on screen
    float depth_bias;     // NDC depth pulled toward the camera
    float band;           // kept where 0 < n.l - alpha < band
    float curvature;      // ... or where |k1| * radius > this
    float radius;         // the model's radius, world units
    float area_per_seed;  // world area each seed stands for
} marks;
