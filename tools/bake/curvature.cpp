// curvature.cpp — Rusinkiewicz, "Estimating Curvatures and Their Derivatives on Triangle
// Meshes" (3DPVT 2004), sections 3 and 4.
#include "curvature.h"

#include <cmath>

#include "mesh_measures.h"

namespace inkbake {
namespace {

// A symmetric 2x2 tensor [[e, f], [f, g]] in some tangent basis.
struct Tensor2 {
    double e = 0, f = 0, g = 0;
};

// Least squares for II in the face frame (u, w): for each side s = p_b - p_a with normal change
// dn = n_b - n_a, II (s.u, s.w) = (dn.u, dn.w). Six equations, three unknowns.
bool face_tensor(const Vec3d p[3], const Vec3d n[3], const Vec3d& u, const Vec3d& w, Tensor2& out) {
    double m[3][3] = {}, r[3] = {};
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        const Vec3d s = p[b] - p[a], dn = n[b] - n[a];
        const double su = dot(s, u), sw = dot(s, w), du = dot(dn, u), dw = dot(dn, w);
        // Rows (su, sw, 0) -> du and (0, su, sw) -> dw, accumulated as normal equations.
        m[0][0] += su * su;
        m[0][1] += su * sw;
        m[1][1] += sw * sw + su * su;
        m[1][2] += su * sw;
        m[2][2] += sw * sw;
        r[0] += su * du;
        r[1] += sw * du + su * dw;
        r[2] += sw * dw;
    }
    m[1][0] = m[0][1];
    m[2][1] = m[1][2];
    // Cramer's rule on the symmetric 3x3 system (m[0][2] = m[2][0] = 0).
    auto det3 = [](const double a[3][3]) {
        return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    const double d = det3(m);
    if (!(std::fabs(d) > 0)) return false;
    double x[3];
    for (int c = 0; c < 3; ++c) {
        double mc[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) mc[i][j] = j == c ? r[i] : m[i][j];
        x[c] = det3(mc) / d;
    }
    out = {x[0], x[1], x[2]};
    return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
}

// The minimal rotation that takes unit normal `from` to unit normal `to`, applied to a vector
// tangent to `from` (Rusinkiewicz's "rotate the coordinate system" step).
Vec3d rotate_tangent(const Vec3d& v, const Vec3d& from, const Vec3d& to) {
    const double c = dot(from, to);
    return v - (dot(v, to) / (1 + c)) * (from + to);
}

}  // namespace

std::vector<PrincipalCurvature> principal_curvatures(const std::vector<emesh::Vertex>& vertices,
                                                     const std::vector<emesh::Triangle>& triangles) {
    const size_t nv = vertices.size();
    std::vector<TangentFrame> frames(nv);
    for (size_t i = 0; i < nv; ++i) frames[i] = tangent_frame(normal_of(vertices, uint32_t(i)));
    const std::vector<std::array<double, 3>> areas = mixed_corner_areas(vertices, triangles);
    std::vector<Tensor2> sum(nv);
    std::vector<double> weight(nv, 0.0);
    for (size_t t = 0; t < triangles.size(); ++t) {
        const emesh::Triangle& tri = triangles[t];
        Vec3d p[3], n[3];
        for (int k = 0; k < 3; ++k) {
            p[k] = position_of(vertices, tri.v[k]);
            n[k] = normal_of(vertices, tri.v[k]);
        }
        const Vec3d face_n = normalized(cross(p[1] - p[0], p[2] - p[0]));
        const Vec3d u = normalized(p[1] - p[0]);
        if (length(face_n) == 0 || length(u) == 0) continue;
        const Vec3d w = cross(face_n, u);
        Tensor2 ii;
        if (!face_tensor(p, n, u, w, ii)) continue;
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = tri.v[k];
            const Vec3d& vn = n[k];
            if (dot(face_n, vn) < -0.99) continue;  // a vertex normal facing away: no stable rotation
            const Vec3d ru = rotate_tangent(u, face_n, vn), rw = rotate_tangent(w, face_n, vn);
            // The vertex frame's axes in the rotated face frame, and II in the vertex frame.
            const double a = dot(frames[v].e1, ru), b = dot(frames[v].e1, rw);
            const double c = dot(frames[v].e2, ru), d = dot(frames[v].e2, rw);
            const double wk = areas[t][size_t(k)];
            sum[v].e += wk * (ii.e * a * a + 2 * ii.f * a * b + ii.g * b * b);
            sum[v].f += wk * (ii.e * a * c + ii.f * (a * d + b * c) + ii.g * b * d);
            sum[v].g += wk * (ii.e * c * c + 2 * ii.f * c * d + ii.g * d * d);
            weight[v] += wk;
        }
    }
    std::vector<PrincipalCurvature> out(nv);
    for (size_t i = 0; i < nv; ++i) {
        out[i].d1 = frames[i].e1;
        if (!(weight[i] > 0)) continue;
        const double e = sum[i].e / weight[i], f = sum[i].f / weight[i], g = sum[i].g / weight[i];
        const double mean = (e + g) / 2, half_gap = std::sqrt((e - g) * (e - g) / 4 + f * f);
        out[i].k1 = mean + half_gap;
        out[i].k2 = mean - half_gap;
        const double angle = 0.5 * std::atan2(2 * f, e - g);  // eigenvector of the larger eigenvalue
        out[i].d1 = std::cos(angle) * frames[i].e1 + std::sin(angle) * frames[i].e2;
    }
    return out;
}

}  // namespace inkbake
