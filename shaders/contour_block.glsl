// The surface strokes' own uniforms, one block for the pass's three programs
// (contour_vertex_values.comp, contour_extract.comp, contour_stroke.vert/.frag), beside
// frame_block.glsl's; runtime/uniform_blocks.h's ContourBlock in C++.
#include "uniform_bindings.glsl"

layout(std140, binding = INKFIN_CONTOUR_BLOCK) uniform ContourBlock {
    vec3 param_center;    // the stroke parameter: angle about this point
    uint triangle_count;
    vec3 param_axis_x;    //   in the plane of these two unit axes
    int pieces;           // segments per triangle; above 1: on the curved surface
    vec3 param_axis_y;
    int has_boundary;     // the boundary buffer is bound
    int kind;             // 0 shadow, 1 silhouette
    uint vertex_count;
    uint capacity;        // segments the buffer holds (the count may pass it)
    float half_width;     // pixels
    float depth_bias;     // NDC depth pulled toward the camera
    float param_scale;    // pixels per radian of the stroke parameter
    float stroke_period;  // pixels along the stroke per texture repeat
    float taper;          // 0: constant width; 1: width varies down to 0
    float taper_period;   // pixels of u per width variation
} contour;
