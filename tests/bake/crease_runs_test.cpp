// The crease rule (b): edges above the angle count only on a long, roughly straight run of one
// kind (ridge or valley); shown on hand-made candidates and on meshes with known edges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "crease_runs.h"
#include "soup_builders.h"

using bake_test::bake_ok;
using inkbake::CreaseCandidate;
using inkbake::select_crease_runs;
using inkbake::Vec3d;

namespace {

// Candidates along a polyline of points, vertex ids 0, 1, 2, ...; ridge_of(i) for edge i.
template <class Ridge>
std::vector<CreaseCandidate> polyline(const std::vector<Vec3d>& points, Ridge ridge_of, uint32_t first_id = 0) {
    std::vector<CreaseCandidate> out;
    for (uint32_t i = 0; i + 1 < points.size(); ++i)
        out.push_back({first_id + i, first_id + i + 1, points[i], points[i + 1], bool(ridge_of(i))});
    return out;
}

size_t kept_count(const std::vector<uint8_t>& kept) {
    size_t n = 0;
    for (uint8_t k : kept) n += k;
    return n;
}

// A box of the given sides, centred on the origin, as 6 quads.
inkbake::PolygonSoup box(float sx, float sy, float sz) {
    std::vector<inkbake::Vec3f> p;
    for (int i = 0; i < 8; ++i) p.push_back({i & 1 ? sx / 2 : -sx / 2, i & 2 ? sy / 2 : -sy / 2, i & 4 ? sz / 2 : -sz / 2});
    return bake_test::soup(p, {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}});
}

// Deterministic noise in [-1, 1] from an index (an integer hash, no library generator).
double noise(uint32_t i) {
    uint32_t h = i * 2654435761u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    return double(h) / 2147483647.5 - 1.0;
}

}  // namespace

TEST(CreaseRuns, AStraightRunOfShortEdgesIsKeptWhole) {
    std::vector<Vec3d> points;
    for (int i = 0; i <= 10; ++i) points.push_back({0.05 * i, 0, 0});  // ten edges of 0.05: 0.5 long
    const auto candidates = polyline(points, [](uint32_t) { return true; });
    EXPECT_EQ(kept_count(select_crease_runs(candidates, 0.45)), 10u);
    EXPECT_EQ(kept_count(select_crease_runs(candidates, 0.55)), 0u);
}

TEST(CreaseRuns, ARunTurningBy30DegreesAVertexContinues) {
    std::vector<Vec3d> points;
    double a = 0;
    Vec3d p{0, 0, 0};
    for (int i = 0; i <= 10; ++i) {
        points.push_back(p);
        p = p + 0.05 * Vec3d{std::cos(a), std::sin(a), 0};
        a += (i % 2 ? -1 : 1) * 30.0 * M_PI / 180.0;  // a zigzag of 30-degree turns, still a line
    }
    EXPECT_EQ(kept_count(select_crease_runs(polyline(points, [](uint32_t) { return true; }), 0.45)), 10u);
}

TEST(CreaseRuns, AZigzagOfRightAnglesIsNoRun) {
    std::vector<Vec3d> points;
    for (int i = 0; i <= 10; ++i) points.push_back({0.05 * ((i + 1) / 2), 0.05 * (i / 2), 0});  // a staircase
    EXPECT_EQ(kept_count(select_crease_runs(polyline(points, [](uint32_t) { return true; }), 0.1)), 0u);
}

TEST(CreaseRuns, RidgesAndValleysInTurnAreNoRun) {
    std::vector<Vec3d> points;
    for (int i = 0; i <= 10; ++i) points.push_back({0.05 * i, 0, 0});
    // Straight, but bending one way and then the other, as noise does.
    EXPECT_EQ(kept_count(select_crease_runs(polyline(points, [](uint32_t i) { return i % 2 == 0; }), 0.1)), 0u);
    // Two edges of one kind, then two of the other: runs of 0.1.
    EXPECT_EQ(kept_count(select_crease_runs(polyline(points, [](uint32_t i) { return (i / 2) % 2 == 0; }), 0.099)), 10u);
}

TEST(CreaseRuns, AShortEdgeJoiningTwoKeptRunsIsKept) {
    // Two long parallel runs and a short edge across their ends, at right angles to both: the
    // short side of a thin plate.
    std::vector<CreaseCandidate> c = polyline({{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}}, [](uint32_t) { return true; });
    const auto second = polyline({{0, 0.05, 0}, {0.5, 0.05, 0}, {1, 0.05, 0}}, [](uint32_t) { return true; }, 10);
    c.insert(c.end(), second.begin(), second.end());
    c.push_back({2, 12, {1, 0, 0}, {1, 0.05, 0}, true});   // joins the two runs' ends
    c.push_back({2, 20, {1, 0, 0}, {1, -0.05, 0}, true});  // leads from one run to nowhere
    const std::vector<uint8_t> kept = select_crease_runs(c, 0.8);
    EXPECT_EQ(std::vector<uint8_t>(kept.begin(), kept.end()), (std::vector<uint8_t>{1, 1, 1, 1, 1, 0}));
}

TEST(CreaseRuns, ASpikeLinksNone) {
    // Six candidates leave one vertex (a noisy vertex pushed out of the surface): opposite ones
    // continue straight, but six lines through one point are no line.
    std::vector<CreaseCandidate> c;
    for (uint32_t i = 0; i < 6; ++i) {
        const double a = i * M_PI / 3;
        c.push_back({0, i + 1, {0, 0, 0}, {0.1 * std::cos(a), 0.1 * std::sin(a), 0}, true});
    }
    EXPECT_EQ(kept_count(select_crease_runs(c, 0.15)), 0u);
    c.resize(2);
    c[1] = {0, 2, {0, 0, 0}, {-0.1, 0, 0}, true};  // two of them alone: one straight line of 0.2
    EXPECT_EQ(kept_count(select_crease_runs(c, 0.15)), 2u);
}

TEST(CreaseRuns, NoMinimumIsThePlainAngleRule) {
    std::vector<Vec3d> points;
    for (int i = 0; i <= 4; ++i) points.push_back({0.05 * ((i + 1) / 2), 0.05 * (i / 2), 0});
    EXPECT_EQ(kept_count(select_crease_runs(polyline(points, [](uint32_t i) { return i % 2 == 1; }), 0)), 4u);
}

TEST(CreaseRuns, CubeHasItsTwelveEdges) {
    const inkbake::BakedMesh m = bake_ok(bake_test::cube_quads());
    EXPECT_EQ(m.stats.angle_crease_edges, 12u);
    EXPECT_EQ(m.stats.run_crease_edges, 12u);
    EXPECT_EQ(m.stats.crease_edges, 12u);
}

TEST(CreaseRuns, ThinPlateKeepsItsShortSides) {
    // 2 x 2 x 0.1: the four 0.1 edges are 0.07 radii, far below the minimum run, and kept as
    // bridges between the long edges.
    const inkbake::BakedMesh m = bake_ok(box(2, 0.1f, 2));
    EXPECT_EQ(m.stats.run_crease_edges, 12u);
    EXPECT_EQ(m.stats.crease_edges, 12u);
    EXPECT_EQ(m.render_vertices.size(), 24u);
}

TEST(CreaseRuns, NoiseCandidatesAreNeverKeptButCrowdTheirVertex) {
    // Two straight candidates through vertex 0, and three more there that were judged noise: five
    // meet, so the two are no line either.
    std::vector<CreaseCandidate> c = {{0, 1, {0, 0, 0}, {0.2, 0, 0}, true}, {0, 2, {0, 0, 0}, {-0.2, 0, 0}, true}};
    EXPECT_EQ(kept_count(select_crease_runs(c, 0.3)), 2u);
    for (uint32_t i = 0; i < 3; ++i) c.push_back({0, 3 + i, {0, 0, 0}, {0, 0.2, 0.1 * i}, true, true});
    EXPECT_EQ(kept_count(select_crease_runs(c, 0.3)), 0u);
    EXPECT_EQ(kept_count(select_crease_runs(c, 0)), 2u);  // without a minimum run: all but the noise
}

TEST(CreaseRuns, NoisySpheresHaveNoCreases) {
    // Spheres of 32 x 64 quads, each vertex moved along its radius by up to 0.5% of the radius
    // (5% of an edge): at the poles' slivers that tilts faces past 40 degrees, in no pattern. Five
    // noise seeds, so the answer is no lucky draw.
    for (uint32_t seed = 0; seed < 5; ++seed) {
        inkbake::PolygonSoup s = bake_test::uv_sphere(32, 64);
        for (uint32_t i = 0; i < s.positions.size(); ++i) {
            const float f = float(1.0 + 0.005 * noise(i + 7919 * seed));
            s.positions[i] = {s.positions[i].x * f, s.positions[i].y * f, s.positions[i].z * f};
        }
        const inkbake::BakedMesh m = bake_ok(std::move(s));
        EXPECT_GT(m.stats.angle_crease_edges, 40u) << seed;  // the plain angle rule draws the noise
        EXPECT_EQ(m.stats.run_crease_edges, 0u) << seed;
        EXPECT_TRUE(m.render_vertices.empty()) << seed;  // smooth: never shaded in facets
    }
}
