// vec3d.h — double-precision 3-vectors for the steps that accumulate many small differences or
// compare nearly parallel normals (vertex normals, quad re-splits, curvature, direction field,
// seeds), and so never work in float. The bake's one double vector type.
#pragma once

#include <cmath>
#include <vector>

#include "emesh.h"

namespace inkbake {

struct Vec3d {
    double x = 0, y = 0, z = 0;
};

inline Vec3d to_vec3d(const float v[3]) { return {v[0], v[1], v[2]}; }
inline Vec3d operator+(const Vec3d& a, const Vec3d& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3d operator-(const Vec3d& a, const Vec3d& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3d operator*(double s, const Vec3d& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3d& operator+=(Vec3d& a, const Vec3d& b) { return a = a + b; }
inline double dot(const Vec3d& a, const Vec3d& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(const Vec3d& a) { return std::sqrt(dot(a, a)); }
// The zero vector stays zero rather than becoming NaN.
inline Vec3d normalized(const Vec3d& a) {
    const double l = length(a);
    return l > 0 ? (1.0 / l) * a : Vec3d{};
}

inline Vec3d position_of(const std::vector<emesh::Vertex>& vs, uint32_t i) { return to_vec3d(vs[i].position); }
inline Vec3d normal_of(const std::vector<emesh::Vertex>& vs, uint32_t i) { return to_vec3d(vs[i].normal); }

// An orthonormal tangent frame (e1, e2) of a unit normal n, with e1 x e2 = n. The choice depends
// on n alone (e1 is n crossed with the axis n is least aligned with), so vertices with equal
// normals, as on a flat region, get equal frames.
struct TangentFrame {
    Vec3d e1, e2;
};
inline TangentFrame tangent_frame(const Vec3d& n) {
    const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
    const Vec3d axis = ax <= ay && ax <= az ? Vec3d{1, 0, 0} : ay <= az ? Vec3d{0, 1, 0} : Vec3d{0, 0, 1};
    const Vec3d e1 = normalized(cross(axis, n));
    return {e1, cross(n, e1)};
}

}  // namespace inkbake
