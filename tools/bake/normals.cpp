// normals.cpp — given normals averaged per vertex, else angle-weighted face normals.
#include "normals.h"

#include <cmath>

#include "vec3d.h"

namespace inkbake {

unsigned angle_weighted_corners(const Vec3d p[3], Vec3d out[3]) {
    const Vec3d n = cross(p[1] - p[0], p[2] - p[0]);
    const double nl = length(n);
    if (!(nl > 0)) return 0;  // zero area: no direction to contribute
    unsigned used = 0;
    for (int k = 0; k < 3; ++k) {
        const Vec3d e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
        const double l1 = length(e1), l2 = length(e2);
        if (!(l1 > 0 && l2 > 0)) continue;
        const double c = std::fmax(-1.0, std::fmin(1.0, dot(e1, e2) / (l1 * l2)));
        const double w = std::acos(c) / nl;  // angle times the unit normal
        out[k] = {n.x * w, n.y * w, n.z * w};
        used |= 1u << k;
    }
    return used;
}

void compute_vertex_normals(std::vector<emesh::Vertex>& vertices, const std::vector<emesh::Triangle>& triangles,
                            const std::vector<SoupTriangle>& corner_normals, const std::vector<Vec3f>& given,
                            BakeStats& stats) {
    const size_t nv = vertices.size();
    std::vector<Vec3d> given_sum(given.empty() ? 0 : nv);
    std::vector<uint8_t> has_given(nv, 0);
    if (!given.empty()) {
        for (size_t t = 0; t < triangles.size(); ++t) {
            // Given normals are looked up by vertex, so the orientation repair's corner swap is harmless.
            const SoupTriangle& src = corner_normals[t];
            for (int k = 0; k < 3; ++k) {
                const uint32_t ni = src.n[k];
                if (ni == kNoNormal || ni >= given.size()) continue;
                const Vec3f& g = given[ni];
                const double len = std::sqrt(double(g.x) * g.x + double(g.y) * g.y + double(g.z) * g.z);
                if (!(len > 0) || !std::isfinite(len)) {
                    ++stats.unusable_given_normals;
                    continue;
                }
                Vec3d& sum = given_sum[src.v[k]];
                sum.x += g.x / len;
                sum.y += g.y / len;
                sum.z += g.z / len;
                has_given[src.v[k]] = 1;
            }
        }
    }
    auto given_is_usable = [&](size_t i) { return has_given[i] && length(given_sum[i]) > 1e-6; };
    // Face normals only where some vertex has no usable given normal: a mesh that brings its
    // normals (most exported ones) skips three arc cosines per triangle and an array.
    bool any_needs_computed = false;
    for (size_t i = 0; i < nv && !any_needs_computed; ++i) any_needs_computed = !given_is_usable(i);
    std::vector<Vec3d> computed_sum(any_needs_computed ? nv : 0);
    if (any_needs_computed) {
        for (size_t t = 0; t < triangles.size(); ++t) {
            const emesh::Triangle& tri = triangles[t];
            const Vec3d p[3] = {position_of(vertices, tri.v[0]), position_of(vertices, tri.v[1]),
                                position_of(vertices, tri.v[2])};
            Vec3d share[3];
            const unsigned used = angle_weighted_corners(p, share);
            for (int k = 0; k < 3; ++k)
                if (used & (1u << k)) computed_sum[tri.v[k]] += share[k];
        }
    }
    for (size_t i = 0; i < nv; ++i) {
        float* out = vertices[i].normal;
        const Vec3d* pick = nullptr;
        if (given_is_usable(i)) {
            pick = &given_sum[i];
            ++stats.given_normals_used;
        } else if (length(computed_sum[i]) > 0) {
            pick = &computed_sum[i];
            ++stats.computed_normals;
        }
        if (!pick) {
            out[0] = 0, out[1] = 1, out[2] = 0;
            ++stats.fallback_normals;
            continue;
        }
        const double l = length(*pick);
        out[0] = float(pick->x / l), out[1] = float(pick->y / l), out[2] = float(pick->z / l);
    }
}

}  // namespace inkbake
