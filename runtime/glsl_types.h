// GLSL's vector types spelled as plain C++ structs, so that a struct declared once in a shader
// include (contour_segment.glsl, chain_structs.glsl) can be included in C++ too and read back
// with the layout std430 gives it: vec4/uvec4/ivec4 members only, 16 bytes each, no padding.
#pragma once

#include <cstdint>

namespace inkfin::glsl {
struct vec4 {
    float x, y, z, w;
};
struct uvec4 {
    uint32_t x, y, z, w;
};
struct ivec4 {
    int32_t x, y, z, w;
};
}  // namespace inkfin::glsl
