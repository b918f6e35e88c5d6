// mesh_measures.cpp — mixed Voronoi areas and corner cotangents, in double precision.
#include "mesh_measures.h"

#include "vec3d.h"

namespace inkbake {
namespace {

struct Corners {
    Vec3d p[3];
    double twice_area;
};
Corners corners_of(const std::vector<emesh::Vertex>& vs, const emesh::Triangle& t) {
    Corners c{{position_of(vs, t.v[0]), position_of(vs, t.v[1]), position_of(vs, t.v[2])}, 0};
    c.twice_area = length(cross(c.p[1] - c.p[0], c.p[2] - c.p[0]));
    return c;
}

// cot of the angle at corner k: dot / |cross| of the two sides leaving it.
double cot_at(const Corners& c, int k) {
    const Vec3d a = c.p[(k + 1) % 3] - c.p[k], b = c.p[(k + 2) % 3] - c.p[k];
    return dot(a, b) / c.twice_area;
}

}  // namespace

VertexMasses lumped_masses(const std::vector<std::array<double, 3>>& corner_areas,
                           const std::vector<emesh::Triangle>& triangles, size_t vertex_count) {
    VertexMasses out;
    out.mass.assign(vertex_count, 0.0);
    for (size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            out.mass[triangles[t].v[k]] += corner_areas[t][size_t(k)];
            out.total_area += corner_areas[t][size_t(k)];
        }
    return out;
}

std::vector<std::array<double, 3>> corner_cotangents(const std::vector<emesh::Vertex>& vertices,
                                                     const std::vector<emesh::Triangle>& triangles) {
    std::vector<std::array<double, 3>> out(triangles.size(), {0, 0, 0});
    for (size_t t = 0; t < triangles.size(); ++t) {
        const Corners c = corners_of(vertices, triangles[t]);
        if (!(c.twice_area > 0)) continue;
        for (int k = 0; k < 3; ++k) out[t][size_t(k)] = cot_at(c, k);
    }
    return out;
}

std::vector<std::array<double, 3>> mixed_corner_areas(const std::vector<emesh::Vertex>& vertices,
                                                      const std::vector<emesh::Triangle>& triangles) {
    std::vector<std::array<double, 3>> out(triangles.size(), {0, 0, 0});
    for (size_t t = 0; t < triangles.size(); ++t) {
        const Corners c = corners_of(vertices, triangles[t]);
        if (!(c.twice_area > 0)) continue;
        const double area = 0.5 * c.twice_area;
        double cot[3];
        for (int k = 0; k < 3; ++k) cot[k] = cot_at(c, k);
        const int obtuse = cot[0] < 0 ? 0 : cot[1] < 0 ? 1 : cot[2] < 0 ? 2 : -1;
        for (int k = 0; k < 3; ++k) {
            if (obtuse >= 0) {
                out[t][size_t(k)] = k == obtuse ? area / 2 : area / 4;
                continue;
            }
            // Voronoi region of corner k: 1/8 (|k,k+1|^2 cot(k+2) + |k,k+2|^2 cot(k+1)).
            const Vec3d a = c.p[(k + 1) % 3] - c.p[k], b = c.p[(k + 2) % 3] - c.p[k];
            out[t][size_t(k)] = (dot(a, a) * cot[(k + 2) % 3] + dot(b, b) * cot[(k + 1) % 3]) / 8;
        }
    }
    return out;
}

}  // namespace inkbake
