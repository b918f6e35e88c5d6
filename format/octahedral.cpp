// octahedral.cpp — SNRM's normal encoding (emesh.h): the octahedral map with 16-bit signed
// normalized coordinates, bit-compatible with GLSL's packSnorm2x16 / unpackSnorm2x16.
#include <cmath>
#include <cstdint>

#include "emesh.h"

namespace emesh {
namespace {

float sign_not_zero(float v) { return v < 0.0f ? -1.0f : 1.0f; }

// packSnorm2x16's rule for one component: round(clamp(c, -1, 1) * 32767).
uint32_t snorm16(float c) {
    const float clamped = std::fmin(std::fmax(c, -1.0f), 1.0f);
    return uint32_t(uint16_t(int16_t(std::lround(clamped * 32767.0f))));
}

// unpackSnorm2x16's rule: clamp(f / 32767, -1, 1).
float unsnorm16(uint32_t bits) {
    return std::fmax(float(int16_t(uint16_t(bits))) / 32767.0f, -1.0f);
}

}  // namespace

uint32_t encode_octahedral(const float normal[3]) {
    const float l1 = std::fabs(normal[0]) + std::fabs(normal[1]) + std::fabs(normal[2]);
    if (!(l1 > 0.0f) || !std::isfinite(l1)) return snorm16(0.0f) | snorm16(0.0f) << 16;  // +Z
    float x = normal[0] / l1, y = normal[1] / l1;
    if (normal[2] < 0.0f) {
        // The lower half folds over the diagonals onto the square's corners.
        const float fx = (1.0f - std::fabs(y)) * sign_not_zero(x);
        const float fy = (1.0f - std::fabs(x)) * sign_not_zero(y);
        x = fx, y = fy;
    }
    return snorm16(x) | snorm16(y) << 16;
}

void decode_octahedral(uint32_t word, float normal[3]) {
    float x = unsnorm16(word & 0xFFFFu), y = unsnorm16(word >> 16);
    const float z = 1.0f - std::fabs(x) - std::fabs(y);
    if (z < 0.0f) {
        const float fx = (1.0f - std::fabs(y)) * sign_not_zero(x);
        const float fy = (1.0f - std::fabs(x)) * sign_not_zero(y);
        x = fx, y = fy;
    }
    const float length = std::sqrt(x * x + y * y + z * z);  // >= 1/sqrt(3): never zero
    normal[0] = x / length;
    normal[1] = y / length;
    normal[2] = z / length;
}

}  // namespace emesh
