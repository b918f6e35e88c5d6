// Exact counts on meshes whose answers are known by construction (the counting rules of
// docs/conventions.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "evo.h"
#include "soup_builders.h"

using bake_test::bake_ok;

namespace {
struct Counts {
    size_t vertices, triangles, edges, boundary, nonmanifold;
};
Counts counts(const inkbake::BakedMesh& m) {
    Counts c{m.vertices.size(), m.triangles.size(), m.edges.size(), 0, 0};
    for (const auto& e : m.edges) {
        c.boundary += (e.flags & emesh::kEdgeBoundary) != 0;
        c.nonmanifold += (e.flags & emesh::kEdgeNonManifold) != 0;
    }
    return c;
}
}  // namespace

TEST(Counts, CubeOfQuadsHas8Vertices12Triangles18EdgesNoBoundary) {
    inkbake::BakedMesh m = bake_ok(bake_test::cube_quads());
    Counts c = counts(m);
    EXPECT_EQ(c.vertices, 8u);
    EXPECT_EQ(c.triangles, 12u);
    EXPECT_EQ(c.edges, 18u);
    EXPECT_EQ(c.boundary, 0u);
    EXPECT_EQ(c.nonmanifold, 0u);
    EXPECT_EQ(m.stats.diagonal_edges, 6u);  // one per quad
    EXPECT_EQ(m.stats.crease_edges, 12u);   // the cube's twelve 90-degree edges, not the diagonals
}

TEST(Counts, CubeWithSplitFaceVerticesWeldsTo8) {
    // 24 positions, as glTF writes a flat-shaded box: welding must not leave false boundaries.
    inkbake::BakedMesh m = bake_ok(bake_test::cube_split_faces());
    Counts c = counts(m);
    EXPECT_EQ(c.vertices, 8u);
    EXPECT_EQ(c.triangles, 12u);
    EXPECT_EQ(c.edges, 18u);
    EXPECT_EQ(c.boundary, 0u);
}

TEST(Counts, Tetrahedron) {
    Counts c = counts(bake_ok(bake_test::tetrahedron()));
    EXPECT_EQ(c.vertices, 4u);
    EXPECT_EQ(c.triangles, 4u);
    EXPECT_EQ(c.edges, 6u);
    EXPECT_EQ(c.boundary, 0u);
}

TEST(Counts, OpenGridHasItsPerimeterAsBoundary) {
    const int nx = 7, ny = 4;
    Counts c = counts(bake_ok(bake_test::grid(nx, ny)));
    EXPECT_EQ(c.vertices, size_t((nx + 1) * (ny + 1)));
    EXPECT_EQ(c.triangles, size_t(2 * nx * ny));
    EXPECT_EQ(c.edges, size_t(nx * (ny + 1) + ny * (nx + 1) + nx * ny));  // rows, columns, diagonals
    EXPECT_EQ(c.boundary, size_t(2 * (nx + ny)));
}

TEST(Counts, ClosedSphereHasEulerCharacteristic2) {
    inkbake::BakedMesh m = bake_ok(bake_test::uv_sphere(12, 20));
    Counts c = counts(m);
    EXPECT_EQ(c.boundary, 0u);
    EXPECT_EQ(int64_t(c.vertices) - int64_t(c.edges) + int64_t(c.triangles), 2);
    EXPECT_GT(bake_test::signed_volume(m), 0.0);
}

TEST(Counts, ConcavePolygonIsTriangulatedInsideItsOutline) {
    // A comb: concave, 12 corners, in a tilted plane so the projection step is exercised.
    const float xs[][2] = {{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
    std::vector<inkbake::Vec3f> p;
    std::vector<uint32_t> poly;
    for (const auto& q : xs) {
        p.push_back({q[0], q[1] * 0.6f, q[1] * 0.8f});  // the plane y = 0.75 z: area scales by 1
        poly.push_back(uint32_t(poly.size()));
    }
    inkbake::BakedMesh m = bake_ok(bake_test::soup(p, {poly}));
    ASSERT_EQ(m.triangles.size(), 10u);  // n - 2
    // Every triangle has positive area along the polygon's normal, and the areas add up to the
    // outline's (a triangle outside the outline would overlap another or add area).
    const double n[3] = {0, -0.8, 0.6};
    double total = 0;
    for (const auto& t : m.triangles) {
        const float* a = m.vertices[t.v[0]].position;
        const float* b = m.vertices[t.v[1]].position;
        const float* c = m.vertices[t.v[2]].position;
        const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const double cr[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
        const double area = 0.5 * (cr[0] * n[0] + cr[1] * n[1] + cr[2] * n[2]);
        EXPECT_GT(area, 0.0);
        total += area;
    }
    EXPECT_NEAR(total, 5 * 3 - 2 * 2, 1e-5);  // the 5x3 box minus the comb's two 1x2 notches
    EXPECT_EQ(m.stats.boundary_edges, 12u);
    EXPECT_EQ(m.stats.diagonal_edges, 9u);
}

TEST(Counts, QuadMeshDiagonalsAreFlaggedAndEdgesOfTheInputAreNot) {
    inkbake::BakedMesh m = bake_ok(bake_test::grid(3, 3));
    size_t diagonals = 0;
    for (const auto& e : m.edges)
        if (e.flags & emesh::kEdgeDiagonal) {
            ++diagonals;
            const float* a = m.vertices[e.v0].position;
            const float* b = m.vertices[e.v1].position;
            EXPECT_TRUE(a[0] != b[0] && a[1] != b[1]) << "a grid line flagged as diagonal";
        }
    EXPECT_EQ(diagonals, 9u);
}

TEST(Counts, ThreeTrianglesOnOneEdgeMakeANonManifoldEdgeThatIsAlwaysDrawn) {
    inkbake::BakedMesh m =
        bake_ok(bake_test::soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}));
    Counts c = counts(m);
    EXPECT_EQ(c.edges, 7u);
    EXPECT_EQ(c.nonmanifold, 1u);
    const std::vector<emesh::Evo> evos = inkbake::build_evos(m.edges, m.vertices);
    for (size_t i = 0; i < m.edges.size(); ++i) {
        const emesh::Edge& e = m.edges[i];
        if (!(e.flags & emesh::kEdgeNonManifold)) continue;
        EXPECT_EQ(e.face_count, 3u);
        EXPECT_TRUE(e.flags & emesh::kEdgeAlwaysDraw);
        EXPECT_EQ(0, std::memcmp(evos[i].v3, evos[i].v2, 12)) << "always-draw EVOs repeat v2 as v3";
    }
}

TEST(Counts, DoubletQuadsDoNotMakeANonManifoldDiagonal) {
    // Suzanne's doublet (suzanne.obj vertices 71, 197, 139, 138, 198): two quads folded around
    // vertex 3 share sides 0-3 and 3-2, so both have 0-2 as their shorter diagonal. Splitting both
    // along it would put four triangles on edge 0-2; one of them must take its other diagonal.
    inkbake::BakedMesh m = bake_ok(bake_test::soup({{-2.494062f, 1.064186f, 4.900767f},
                                                    {-2.455f, 1.126686f, 4.885142f},
                                                    {-2.494062f, 1.111061f, 4.84608f},
                                                    {-2.494062f, 1.056373f, 4.853892f},
                                                    {-2.533125f, 1.126686f, 4.885142f}},
                                                   {{0, 1, 2, 3}, {0, 3, 2, 4}}));
    EXPECT_EQ(m.triangles.size(), 4u);
    EXPECT_EQ(m.stats.nonmanifold_edges, 0u);
    EXPECT_EQ(m.stats.resplit_quads, 1u);
    EXPECT_EQ(m.edges.size(), 6u + 2u);  // six distinct quad sides, two diagonals
    EXPECT_EQ(m.stats.boundary_edges, 4u);
}
