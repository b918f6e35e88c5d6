// Bad data: non-finite positions, degenerate faces, empty input, welding tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "soup_builders.h"

using bake_test::bake_ok;

TEST(Repair, NonFinitePositionsAreDroppedWithTheirPolygonsAndAWarning) {
    const float nan = std::nanf("");
    inkbake::BakedMesh m = bake_ok(bake_test::soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {nan, 0, 0}, {INFINITY, 1, 1}},
                                                   {{0, 1, 2}, {0, 3, 1}, {4, 1, 2}}));
    EXPECT_EQ(m.triangles.size(), 1u);
    EXPECT_EQ(m.vertices.size(), 3u);
    EXPECT_EQ(m.stats.nonfinite_positions, 2u);
    ASSERT_FALSE(m.warnings.empty());
    EXPECT_EQ(m.warnings[0], "dropped 2 positions with NaN or infinite coordinates and the 2 polygons using them");
    for (const auto& v : m.vertices)
        for (int a = 0; a < 3; ++a) EXPECT_TRUE(std::isfinite(v.position[a]) && std::isfinite(v.normal[a]));
}

TEST(Repair, OnlyNonFinitePositionsIsAnError) {
    const float nan = std::nanf("");
    inkbake::BakedMesh m;
    inkbake::BakeError e = inkbake::bake(bake_test::soup({{nan, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}), {}, m);
    EXPECT_EQ(e.message, "no triangles: all 1 polygon is degenerate or use non-finite positions");
}

TEST(Repair, TrianglesRepeatingAWeldedVertexAreDropped) {
    // Positions 1 and 3 are the same point: the second triangle collapses after welding.
    inkbake::BakedMesh m = bake_ok(bake_test::soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}}, {{0, 1, 2}, {1, 3, 2}}));
    EXPECT_EQ(m.triangles.size(), 1u);
    EXPECT_EQ(m.stats.degenerate_dropped, 1u);
    EXPECT_EQ(m.vertices.size(), 3u);
}

TEST(Repair, NoFacesIsAnError) {
    inkbake::BakedMesh m;
    inkbake::BakeError e = inkbake::bake(bake_test::soup({{0, 0, 0}}, {}), {}, m);
    EXPECT_EQ(e.message, "no triangles: the file holds no faces");
}

TEST(Repair, WeldToleranceJoinsNearbyPositionsAndExactWeldDoesNot) {
    auto two_triangles = [] {
        // Two triangles sharing an edge whose copies differ by 1e-6.
        return bake_test::soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e-6f, 0, 0}, {0, 1 + 1e-6f, 0}, {1, 1, 0}},
                               {{0, 1, 2}, {4, 3, 5}});
    };
    inkbake::BakedMesh exact = bake_ok(two_triangles());
    EXPECT_EQ(exact.vertices.size(), 6u);
    EXPECT_EQ(exact.stats.boundary_edges, 6u);
    inkbake::BakeOptions o;
    o.weld_epsilon = 1e-5f;
    inkbake::BakedMesh welded = bake_ok(two_triangles(), o);
    EXPECT_EQ(welded.vertices.size(), 4u);
    EXPECT_EQ(welded.edges.size(), 5u);
    EXPECT_EQ(welded.stats.boundary_edges, 4u);
}

TEST(Repair, NegativeZeroWeldsWithPositiveZero) {
    inkbake::BakedMesh m =
        bake_ok(bake_test::soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.0f, -0.0f, 0}, {1, 1, 0}}, {{0, 1, 2}, {2, 1, 4}, {3, 1, 2}}));
    EXPECT_EQ(m.vertices.size(), 4u);
}

TEST(Repair, PolygonWithRepeatedCornersStillTriangulates) {
    // A quad written with its second corner twice (as some exporters do).
    inkbake::BakedMesh m = bake_ok(bake_test::soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 1, 2, 3}}));
    EXPECT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.edges.size(), 5u);
}

TEST(Repair, UnusableGivenNormalsAreRecomputedWithAWarning) {
    inkbake::PolygonSoup s = bake_test::soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {});
    s.normals = {{std::nanf(""), 0, 0}, {0, 0, 0}};
    const uint32_t pos[3] = {0, 1, 2}, nrm[3] = {0, 1, inkbake::kNoNormal};
    s.add_polygon(pos, nrm, 3);
    inkbake::BakedMesh m = bake_test::bake_ok(std::move(s));
    for (const auto& v : m.vertices) EXPECT_NEAR(v.normal[2], 1.0f, 1e-6);
    EXPECT_EQ(m.stats.unusable_given_normals, 2u);
    ASSERT_FALSE(m.warnings.empty());
    EXPECT_EQ(m.warnings.back(), "ignored 2 given normals that are zero, NaN or infinite (computed from the faces instead)");
}

TEST(Repair, CoordinatesWhoseRadiusOverflowsFloatAreRefused) {
    // Every coordinate is finite, but the distance between the corners is not representable.
    inkbake::BakedMesh m;
    inkbake::BakeError e =
        inkbake::bake(bake_test::soup({{-3e38f, -3e38f, 0}, {3e38f, -3e38f, 0}, {0, 3e38f, 3e38f}}, {{0, 1, 2}}), {}, m);
    EXPECT_EQ(e.message, "coordinates too large: the model's radius overflows 32-bit floats");
}
