// Subdivision through OpenSubdiv: counts that follow each scheme exactly, boundaries and creases
// that stay sharp, and the size limit.
#include <gtest/gtest.h>

#include <cmath>

#include "soup_builders.h"

using bake_test::bake_ok;

namespace {

inkbake::BakeOptions subdivided(int levels, inkbake::SubdivisionScheme scheme = inkbake::SubdivisionScheme::catmark) {
    inkbake::BakeOptions o;
    o.subdivide_levels = levels;
    o.scheme = scheme;
    return o;
}

size_t count_flag(const inkbake::BakedMesh& m, uint32_t flag) {
    size_t n = 0;
    for (const auto& e : m.edges) n += (e.flags & flag) != 0;
    return n;
}

double max_abs_coordinate(const float* p) { return std::fmax(std::fabs(p[0]), std::fmax(std::fabs(p[1]), std::fabs(p[2]))); }

// Angle in degrees between the two faces of an edge (0 for a flat edge).
double dihedral_deg(const inkbake::BakedMesh& m, const emesh::Edge& e) {
    auto normal = [&](uint32_t f, double n[3]) {
        const float* a = m.vertices[m.triangles[f].v[0]].position;
        const float* b = m.vertices[m.triangles[f].v[1]].position;
        const float* c = m.vertices[m.triangles[f].v[2]].position;
        const double u[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
        const double v[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
        n[0] = u[1] * v[2] - u[2] * v[1], n[1] = u[2] * v[0] - u[0] * v[2], n[2] = u[0] * v[1] - u[1] * v[0];
        const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int k = 0; k < 3; ++k) n[k] /= l;
    };
    double a[3], b[3];
    normal(e.f0, a);
    normal(e.f1, b);
    return std::acos(std::fmax(-1.0, std::fmin(1.0, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]))) * 180 / M_PI;
}

}  // namespace

TEST(Subdivide, CatmullClarkCubeHas6Times4PowNQuads) {
    // A closed quad mesh of F faces: F 4^N quads, 2 F 4^N edges, V = E - F + 2 (a sphere).
    for (int n = 1; n <= 2; ++n) {
        inkbake::BakedMesh m = bake_ok(bake_test::cube_quads(), subdivided(n));
        const size_t quads = 6u << (2 * n), quad_edges = 2 * quads, vertices = quad_edges - quads + 2;
        EXPECT_EQ(m.stats.subdivision_output_faces, quads) << "N = " << n;
        EXPECT_EQ(m.vertices.size(), vertices) << "N = " << n;     // 26, 98
        EXPECT_EQ(m.triangles.size(), 2 * quads) << "N = " << n;   // 48, 192
        EXPECT_EQ(m.edges.size(), quad_edges + quads) << "N = " << n;  // each quad's diagonal too
        EXPECT_EQ(count_flag(m, emesh::kEdgeDiagonal), quads);
        EXPECT_EQ(count_flag(m, emesh::kEdgeBoundary), 0u);
    }
}

TEST(Subdivide, OpenGridKeepsItsBoundaryAndCorners) {
    const int nx = 3, ny = 2, n = 2;
    inkbake::BakedMesh m = bake_ok(bake_test::grid(nx, ny), subdivided(n));
    const int sx = nx << n, sy = ny << n;  // quads per side after N levels
    EXPECT_EQ(m.stats.subdivision_output_faces, size_t(sx * sy));
    EXPECT_EQ(m.vertices.size(), size_t((sx + 1) * (sy + 1)));
    EXPECT_EQ(count_flag(m, emesh::kEdgeBoundary), size_t(2 * (sx + sy)));
    // Boundary interpolation with corners: the outline stays the rectangle, corners included
    // (a smooth corner rule would pull them inward and shrink the bounds).
    float lo[3], hi[3], radius;
    emesh::compute_bounds({m.vertices.data(), m.vertices.size()}, lo, hi, radius);
    EXPECT_EQ(lo[0], 0.0f);
    EXPECT_EQ(lo[1], 0.0f);
    EXPECT_EQ(hi[0], float(nx));
    EXPECT_EQ(hi[1], float(ny));
    size_t corners_found = 0;
    for (const auto& v : m.vertices)
        corners_found += (v.position[0] == 0 || v.position[0] == nx) && (v.position[1] == 0 || v.position[1] == ny);
    EXPECT_EQ(corners_found, 4u);
}

TEST(Subdivide, LoopSplitsEveryTriangleInFour) {
    const int n = 2;
    inkbake::BakedMesh m = bake_ok(bake_test::tetrahedron(), subdivided(n, inkbake::SubdivisionScheme::loop));
    const size_t tris = 4u << (2 * n), edges = tris * 3 / 2;
    EXPECT_EQ(m.triangles.size(), tris);  // 64
    EXPECT_EQ(m.edges.size(), edges);     // 96: no diagonals, loop makes triangles
    EXPECT_EQ(m.vertices.size(), edges - tris + 2);
    EXPECT_EQ(count_flag(m, emesh::kEdgeDiagonal), 0u);
}

TEST(Subdivide, LoopTriangulatesQuadsFirst) {
    // The cube's 6 quads become 12 triangles, then 12 * 4^N.
    inkbake::BakedMesh m = bake_ok(bake_test::cube_quads(), subdivided(1, inkbake::SubdivisionScheme::loop));
    EXPECT_EQ(m.stats.subdivision_input_faces, 12u);
    EXPECT_EQ(m.triangles.size(), 48u);
    EXPECT_EQ(m.vertices.size(), 26u);
}

TEST(Subdivide, BilinearKeepsThePointsOnTheCoarseFaces) {
    inkbake::BakeOptions o = subdivided(2, inkbake::SubdivisionScheme::bilinear);
    o.crease_angle_deg = 180;  // no creases: bilinear stays flat regardless
    inkbake::BakedMesh m = bake_ok(bake_test::cube_quads(), o);
    EXPECT_EQ(m.vertices.size(), 98u);
    EXPECT_EQ(m.triangles.size(), 192u);
    for (const auto& v : m.vertices) EXPECT_EQ(max_abs_coordinate(v.position), 1.0);
}

TEST(Subdivide, SharpCubeEdgesKeepTheirRightAnglesAndCorners) {
    // Default crease angle 40: all twelve 90-degree edges are creases, made infinitely sharp.
    inkbake::BakedMesh m = bake_ok(bake_test::cube_quads(), subdivided(2));
    EXPECT_EQ(m.stats.sharp_edges, 12u);
    size_t corners = 0, along_original_edges = 0;
    for (const auto& v : m.vertices) {
        EXPECT_NEAR(max_abs_coordinate(v.position), 1.0, 1e-6);  // faces stay flat
        corners += std::fabs(v.position[0]) == 1 && std::fabs(v.position[1]) == 1 && std::fabs(v.position[2]) == 1;
    }
    EXPECT_EQ(corners, 8u);
    for (const auto& e : m.edges) {
        const float* a = m.vertices[e.v0].position;
        const float* b = m.vertices[e.v1].position;
        int on_cube_edge = 0;  // both ends share two coordinates of magnitude 1
        for (int i = 0; i < 3; ++i)
            for (int j = i + 1; j < 3; ++j)
                on_cube_edge += std::fabs(a[i]) == 1 && std::fabs(a[j]) == 1 && a[i] == b[i] && a[j] == b[j];
        if (!on_cube_edge) continue;
        ++along_original_edges;
        EXPECT_NEAR(dihedral_deg(m, e), 90.0, 1e-3);
        EXPECT_TRUE(e.flags & emesh::kEdgeCrease);
    }
    EXPECT_EQ(along_original_edges, 12u * 4);  // each original edge split into 2^N
}

TEST(Subdivide, WithoutCreasesTheCubeRoundsOff) {
    // The counter-test: with no crease angle reached, Catmull-Clark pulls the corners inward.
    inkbake::BakeOptions o = subdivided(2);
    o.crease_angle_deg = 180;
    inkbake::BakedMesh m = bake_ok(bake_test::cube_quads(), o);
    EXPECT_EQ(m.stats.sharp_edges, 0u);
    for (const auto& v : m.vertices) EXPECT_LT(std::fabs(v.position[0]) + std::fabs(v.position[1]) + std::fabs(v.position[2]), 2.9);
}

TEST(Subdivide, GivenNormalsAreDroppedAndRecomputed) {
    inkbake::PolygonSoup s = bake_test::cube_quads();
    s.normals = {{0, 0, 1}};
    s.corner_normal.assign(s.corner_position.size(), 0);  // every corner claims +Z: wrong on purpose
    inkbake::BakedMesh m = bake_ok(std::move(s), subdivided(1));
    EXPECT_EQ(m.stats.dropped_given_normals, 24u);
    EXPECT_EQ(m.stats.given_normals_used, 0u);
    EXPECT_EQ(m.stats.computed_normals, m.vertices.size());
}

TEST(Subdivide, RefusesAResultBeyondTheLimitBeforeAllocating) {
    inkbake::BakedMesh m;
    inkbake::BakeError e = inkbake::bake(bake_test::cube_quads(), subdivided(40), m);
    ASSERT_TRUE(e);
    EXPECT_NE(e.message.find("--subdivide 40 would make about more than 2^64 triangles"), std::string::npos) << e.message;
    e = inkbake::bake(bake_test::grid(64, 64), subdivided(11), m);  // 4096 quads * 4^11 * 2 = 2^35 triangles > 2^28
    ASSERT_TRUE(e);
    EXPECT_NE(e.message.find("34359738368 triangles"), std::string::npos) << e.message;
}
