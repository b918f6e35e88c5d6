// The render tests' own files are valid files: `emesh validate` accepts every kind of mesh
// test_meshes.cpp writes, and the invariants SPEC.md states for EDGE and EVOS hold, checked here
// from the triangles alone (edges sorted and unique, one record per triangle side, f0 and f1 the
// two lowest triangles, flags, EVOs equal to the vertices).
#include <algorithm>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "emesh.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

// Three triangles on one edge (0, 1): a non-manifold edge, and a vertex (5) no triangle uses.
TestMesh make_three_pages() {
    TestMesh mesh;
    const float points[6][3] = {{0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 1}, {-1, 0, -1}, {5, 5, 5}};
    for (const auto& p : points) {
        emesh::Vertex v{};
        std::memcpy(v.position, p, sizeof v.position);
        v.normal[1] = 1;
        mesh.vertices.push_back(v);
    }
    mesh.triangles = {{{0, 1, 2}}, {{1, 0, 3}}, {{0, 1, 4}}};
    return mesh;
}

std::vector<std::pair<std::string, TestMesh>> every_kind() {
    return {{"uv_sphere", make_uv_sphere(12, 6)},       {"icosphere", make_icosphere(1)},
            {"cube", make_cube()},                      {"two_cubes", make_cube_hiding_a_cube()},
            {"moebius", make_moebius_strip(12, 2, 0.4)}, {"tube", make_tilted_tube(8, 3, 1.5, 30)},
            {"three_pages", make_three_pages()},        {"empty", TestMesh{}}};
}

TEST(TestMeshFiles, EmeshValidateAcceptsEveryKind) {
    const std::string emesh_program = std::string(INKFIN_BIN_DIR) + "/emesh";
    for (const auto& [name, mesh] : every_kind()) {
        SCOPED_TRACE(name);
        const std::string file = scratch_dir() + "valid_" + name + ".emesh";
        write_emesh(file, mesh);
        const RunResult run = run_program(emesh_program, {"validate", file});
        EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
    }
}

TEST(TestMeshFiles, EdgesAreSortedAndAgreeWithTheTriangles) {
    for (const auto& [name, input] : every_kind()) {
        SCOPED_TRACE(name);
        const std::vector<uint8_t> bytes = to_emesh_bytes(input);
        emesh::View view;
        ASSERT_FALSE(emesh::open(bytes.data(), bytes.size(), view));
        // Every vertex used: the unused one of make_three_pages() is dropped.
        std::set<uint32_t> used;
        for (size_t t = 0; t < view.triangles.size; ++t)
            for (uint32_t v : view.triangles.data[t].v) used.insert(v);
        EXPECT_EQ(used.size(), view.vertices.size);
        // The sides of each vertex pair, in triangle order, from TRIS.
        struct Side {
            uint32_t from, to, third, face;
        };
        std::map<std::pair<uint32_t, uint32_t>, std::vector<Side>> sides;
        for (uint32_t t = 0; t < view.triangles.size; ++t) {
            const uint32_t* v = view.triangles.data[t].v;
            for (int k = 0; k < 3; ++k) sides[std::minmax(v[k], v[(k + 1) % 3])].push_back({v[k], v[(k + 1) % 3], v[(k + 2) % 3], t});
        }
        ASSERT_EQ(view.edges.size, sides.size()) << "one edge record per vertex pair";
        ASSERT_EQ(view.evos.size, view.edges.size);
        size_t i = 0;
        for (const auto& [pair, list] : sides) {
            const emesh::Edge& e = view.edges.data[i];
            SCOPED_TRACE("edge " + std::to_string(i));
            // Sorted by (smaller endpoint, larger endpoint): record i is the i-th pair in order.
            EXPECT_EQ((std::pair<uint32_t, uint32_t>(std::minmax(e.v0, e.v1))), pair);
            EXPECT_EQ(e.face_count, list.size());
            EXPECT_EQ(e.v0, list[0].from);
            EXPECT_EQ(e.v1, list[0].to);
            EXPECT_EQ(e.v2, list[0].third);
            EXPECT_EQ(e.f0, list[0].face);
            const bool boundary = list.size() == 1, nonmanifold = list.size() > 2;
            EXPECT_EQ(e.f1, boundary ? emesh::kNoIndex : list[1].face);
            EXPECT_EQ(e.v3, boundary ? emesh::kNoIndex : list[1].third);
            EXPECT_EQ(bool(e.flags & emesh::kEdgeBoundary), boundary);
            EXPECT_EQ(bool(e.flags & emesh::kEdgeNonManifold), nonmanifold);
            EXPECT_EQ(bool(e.flags & emesh::kEdgeAlwaysDraw), boundary || nonmanifold);
            EXPECT_EQ(bool(e.flags & emesh::kEdgeInconsistent), !boundary && list[1].from == list[0].from);
            // EVO: the positions of v0, v1, v2 and v3 (v2 again when always drawn), the normals of v0, v1.
            const emesh::Evo& o = view.evos.data[i];
            const uint32_t v3 = boundary || nonmanifold ? e.v2 : e.v3;
            const float* expected[6] = {view.vertices.data[e.v0].position, view.vertices.data[e.v1].position,
                                        view.vertices.data[e.v2].position, view.vertices.data[v3].position,
                                        view.vertices.data[e.v0].normal,   view.vertices.data[e.v1].normal};
            const float* actual[6] = {o.v0, o.v1, o.v2, o.v3, o.n0, o.n1};
            for (int f = 0; f < 6; ++f) EXPECT_EQ(std::memcmp(expected[f], actual[f], 12), 0) << "EVO field " << f;
            ++i;
        }
    }
}

}  // namespace
}  // namespace inkfin_test
