// Edge records against the triangles they come from, orientation repair, creases and normals.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <tuple>

#include "evo.h"
#include "soup_builders.h"
#include "topology.h"

using bake_test::bake_ok;

namespace {

// Whether triangle t runs a -> b.
bool runs(const emesh::Triangle& t, uint32_t a, uint32_t b) {
    for (int k = 0; k < 3; ++k)
        if (t.v[k] == a && t.v[(k + 1) % 3] == b) return true;
    return false;
}
uint32_t third(const emesh::Triangle& t, uint32_t a, uint32_t b) {
    for (uint32_t v : t.v)
        if (v != a && v != b) return v;
    return emesh::kNoIndex;
}

void expect_edges_describe_triangles(const inkbake::BakedMesh& m) {
    const std::vector<emesh::Evo> evos = inkbake::build_evos(m.edges, m.vertices);
    for (size_t i = 0; i < m.edges.size(); ++i) {
        const emesh::Edge& e = m.edges[i];
        ASSERT_LT(e.f0, m.triangles.size());
        EXPECT_TRUE(runs(m.triangles[e.f0], e.v0, e.v1)) << "edge " << i;
        EXPECT_EQ(third(m.triangles[e.f0], e.v0, e.v1), e.v2);
        if (e.f1 != emesh::kNoIndex) {
            EXPECT_GT(e.f1, e.f0);
            EXPECT_EQ(third(m.triangles[e.f1], e.v0, e.v1), e.v3);
            if (!(e.flags & emesh::kEdgeInconsistent)) {
                EXPECT_TRUE(runs(m.triangles[e.f1], e.v1, e.v0)) << "edge " << i;
            }
        }
        // The EVO is the edge's vertices and normals, bit for bit.
        const uint32_t v3 = (e.flags & emesh::kEdgeAlwaysDraw) ? e.v2 : e.v3;
        EXPECT_EQ(0, std::memcmp(evos[i].v0, m.vertices[e.v0].position, 12));
        EXPECT_EQ(0, std::memcmp(evos[i].v3, m.vertices[v3].position, 12));
        EXPECT_EQ(0, std::memcmp(evos[i].n1, m.vertices[e.v1].normal, 12));
    }
}

}  // namespace

TEST(Topology, EveryEdgeRecordMatchesItsTriangles) {
    expect_edges_describe_triangles(bake_ok(bake_test::uv_sphere(9, 13)));
    expect_edges_describe_triangles(bake_ok(bake_test::grid(5, 2)));
    expect_edges_describe_triangles(bake_ok(bake_test::cube_quads()));
}

TEST(Topology, EdgesAreSortedAndUnique) {
    inkbake::BakedMesh m = bake_ok(bake_test::uv_sphere(6, 8));
    for (size_t i = 1; i < m.edges.size(); ++i) {
        auto key = [](const emesh::Edge& e) {
            return std::make_pair(std::min(e.v0, e.v1), std::max(e.v0, e.v1));
        };
        EXPECT_LT(key(m.edges[i - 1]), key(m.edges[i]));
    }
}

TEST(Topology, OneReversedQuadIsRepairedAndReported) {
    inkbake::PolygonSoup s = bake_test::cube_quads();
    // Reverse the first quad's corners.
    std::swap(s.corner_position[1], s.corner_position[3]);
    inkbake::BakedMesh m = bake_ok(std::move(s));
    EXPECT_EQ(m.stats.inconsistent_edges_found, 4u);
    EXPECT_EQ(m.stats.flipped_triangles, 2u);
    EXPECT_EQ(m.stats.inconsistent_edges, 0u);
    EXPECT_GT(bake_test::signed_volume(m), 0.0);
    ASSERT_FALSE(m.warnings.empty());
    EXPECT_NE(m.warnings.back().find("4 edges join triangles of opposite winding"), std::string::npos) << m.warnings.back();
    expect_edges_describe_triangles(m);
}

TEST(Topology, ReversedQuadIsOnlyFlaggedWithKeepOrientation) {
    inkbake::PolygonSoup s = bake_test::cube_quads();
    std::swap(s.corner_position[1], s.corner_position[3]);
    inkbake::BakeOptions o;
    o.fix_orientation = false;
    inkbake::BakedMesh m = bake_ok(std::move(s), o);
    EXPECT_EQ(m.stats.flipped_triangles, 0u);
    EXPECT_EQ(m.stats.inconsistent_edges, 4u);
    size_t flagged = 0;
    for (const auto& e : m.edges) flagged += (e.flags & emesh::kEdgeInconsistent) != 0;
    EXPECT_EQ(flagged, 4u);
}

TEST(Topology, InsideOutClosedMeshIsTurnedOutward) {
    inkbake::PolygonSoup s = bake_test::cube_quads();
    for (size_t f = 0; f < s.polygon_count(); ++f)
        std::reverse(s.corner_position.begin() + s.face_offsets[f], s.corner_position.begin() + s.face_offsets[f + 1]);
    inkbake::BakedMesh m = bake_ok(std::move(s));
    EXPECT_EQ(m.stats.flipped_triangles, 12u);
    EXPECT_GT(bake_test::signed_volume(m), 0.0);
}

TEST(Topology, ComputedNormalsAreAngleWeightedAndUnit) {
    inkbake::BakedMesh m = bake_ok(bake_test::cube_quads());
    // At a cube corner the three faces meet at right angles; angle weighting gives the diagonal
    // whatever the triangulation (area or count weighting would not).
    for (const auto& v : m.vertices)
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(v.normal[a], (v.position[a] > 0 ? 1 : -1) / std::sqrt(3.0f), 1e-6);
    EXPECT_EQ(m.stats.computed_normals, 8u);
}

TEST(Topology, GivenNormalsAreKeptAndNormalized) {
    inkbake::PolygonSoup s = bake_test::soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {});
    s.normals = {{0, 0, 2}, {0, 0.6f, 0.8f}};
    const uint32_t pos[3] = {0, 1, 2}, nrm[3] = {0, 1, 0};
    s.add_polygon(pos, nrm, 3);
    inkbake::BakedMesh m = bake_ok(std::move(s));
    EXPECT_FLOAT_EQ(m.vertices[0].normal[2], 1.0f);
    EXPECT_FLOAT_EQ(m.vertices[1].normal[1], 0.6f);
    EXPECT_FLOAT_EQ(m.vertices[1].normal[2], 0.8f);
    EXPECT_EQ(m.stats.given_normals_used, 3u);
}

// A mesh with normals on only some corners: those vertices keep them, the others (and one whose
// given normals cancel out) get the faces' angle-weighted normal.
TEST(Topology, VerticesWithoutUsableGivenNormalsGetComputedOnes) {
    inkbake::PolygonSoup s = bake_test::soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {});
    s.normals = {{1, 0, 0}, {-1, 0, 0}};
    const uint32_t a[3] = {0, 1, 2}, a_normals[3] = {0, 0, inkbake::kNoNormal};
    const uint32_t b[3] = {2, 1, 3}, b_normals[3] = {inkbake::kNoNormal, 1, inkbake::kNoNormal};
    s.add_polygon(a, a_normals, 3);
    s.add_polygon(b, b_normals, 3);
    inkbake::BakedMesh m = bake_ok(std::move(s));
    EXPECT_EQ(m.stats.given_normals_used, 1u);  // vertex 0
    EXPECT_EQ(m.stats.computed_normals, 3u);    // vertex 1 (+x and -x cancel), 2 and 3
    EXPECT_FLOAT_EQ(m.vertices[0].normal[0], 1.0f);
    for (int v = 1; v < 4; ++v) EXPECT_FLOAT_EQ(std::fabs(m.vertices[v].normal[2]), 1.0f) << "vertex " << v;
}

TEST(Topology, UpZTurnsZToY) {
    inkbake::BakeOptions o;
    o.up = inkbake::UpAxis::z;
    inkbake::BakedMesh m = bake_ok(bake_test::soup({{0, 0, 0}, {1, 0, 0}, {0, 0, 2}}, {{0, 1, 2}}), o);
    EXPECT_EQ(m.vertices[2].position[0], 0.0f);
    EXPECT_EQ(m.vertices[2].position[1], 2.0f);
    EXPECT_EQ(m.vertices[2].position[2], 0.0f);
    // The triangle faced -Y in the Z-up file (x cross z = -y); turned, it faces +Z.
    EXPECT_NEAR(m.vertices[0].normal[2], 1.0f, 1e-6);
}

namespace {

// What group_edges must return, by brute force: every side keyed by (smaller endpoint, larger
// endpoint, side), sorted; a group per distinct endpoint pair.
inkbake::EdgeGroups reference_groups(const std::vector<emesh::Triangle>& tris) {
    std::vector<std::tuple<uint32_t, uint32_t, uint32_t>> keyed;
    for (uint32_t s = 0; s < tris.size() * 3; ++s) {
        const uint32_t a = tris[s / 3].v[s % 3], b = tris[s / 3].v[(s % 3 + 1) % 3];
        keyed.emplace_back(std::min(a, b), std::max(a, b), s);
    }
    std::sort(keyed.begin(), keyed.end());
    inkbake::EdgeGroups g;
    g.sides.resize(keyed.size());
    g.twin.assign(keyed.size(), emesh::kNoIndex);
    for (size_t i = 0; i < keyed.size(); ++i) {
        const auto [lo, hi, s] = keyed[i];
        if (i == 0 || std::get<0>(keyed[i - 1]) != lo || std::get<1>(keyed[i - 1]) != hi)
            g.offsets.push_back(uint32_t(i));
        g.sides[i] = s;
    }
    g.offsets.push_back(uint32_t(keyed.size()));
    for (size_t group = 0; group < g.size(); ++group)
        if (g.offsets[group + 1] - g.offsets[group] == 2) {
            const uint32_t a = g.sides[g.offsets[group]], b = g.sides[g.offsets[group] + 1];
            g.twin[a] = b;
            g.twin[b] = a;
        }
    return g;
}

void expect_groups_equal(const inkbake::EdgeGroups& got, const inkbake::EdgeGroups& want) {
    EXPECT_EQ(got.offsets, want.offsets);
    EXPECT_EQ(got.sides, want.sides);
    EXPECT_EQ(got.twin, want.twin);
}

}  // namespace

// group_edges splits the vertices into one range per thread; the result must not depend on it.
// 180,000 vertices give more than one range; the shuffled numbering makes neighbours far apart.
TEST(Topology, EdgeGroupsAreTheSortedSidePairsWithOneOrManyThreads) {
    inkbake::BakedMesh m = bake_ok(bake_test::grid(424, 424));
    std::vector<emesh::Triangle> tris = m.triangles;
    std::vector<uint32_t> renumber(m.vertices.size());
    for (uint32_t i = 0; i < renumber.size(); ++i) renumber[i] = uint32_t((uint64_t(i) * 7919) % renumber.size());
    for (emesh::Triangle& t : tris)
        for (uint32_t& v : t.v) v = renumber[v];
    ASSERT_GT(m.vertices.size(), 2u << 16);
    const inkbake::EdgeGroups want = reference_groups(tris);
    for (const char* threads : {"1", "2", "3"}) {
        setenv("INKFIN_THREADS", threads, 1);
        expect_groups_equal(inkbake::group_edges(tris, m.vertices.size()), want);
    }
    unsetenv("INKFIN_THREADS");
}

// A vertex shared by more than 32 sides is sorted differently (std::sort); a fan of 100
// triangles around one centre, with a few sides repeated, covers it.
TEST(Topology, HighValenceVertexGroupsMatchTheReference) {
    std::vector<emesh::Triangle> tris;
    for (uint32_t i = 0; i < 100; ++i) tris.push_back({{0, 1 + i, 1 + (i + 1) % 100}});
    tris.push_back({{0, 5, 6}});  // a third face on two spokes and a rim edge
    const inkbake::EdgeGroups got = inkbake::group_edges(tris, 101);
    expect_groups_equal(got, reference_groups(tris));
    EXPECT_EQ(got.size(), 200u);
}
