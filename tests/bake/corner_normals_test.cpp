// Corner normals and render vertices: given normals kept per corner, auto smooth split at hard
// edges, a smooth mesh left without render vertices, against answers known by construction.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "corner_normals.h"
#include "importers.h"
#include "soup_builders.h"
#include "vec3d.h"

using bake_test::bake_ok;
using inkbake::Vec3d;
using inkbake::Vec3f;

namespace {

// The normal a corner shades with: its render vertex's, or VERT's in a mesh without them.
Vec3f corner_normal(const inkbake::BakedMesh& m, size_t t, int k) {
    const float* n = m.render_vertices.empty() ? m.vertices[m.triangles[t].v[k]].normal
                                               : m.render_vertices[m.render_triangles[t].v[k]].normal;
    return {n[0], n[1], n[2]};
}

bool same_bits(const Vec3f& a, const Vec3f& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// What format 1.2 asks of the three arrays (RVTX, RMAP, RTRI).
void expect_render_contract(const inkbake::BakedMesh& m) {
    ASSERT_EQ(m.render_map.size(), m.render_vertices.size());
    ASSERT_EQ(m.render_triangles.size(), m.triangles.size());
    std::vector<bool> covered(m.vertices.size(), false);
    for (size_t i = 0; i < m.render_map.size(); ++i) {
        const uint32_t v = m.render_map[i];
        ASSERT_LT(v, m.vertices.size());
        if (i) {
            EXPECT_LE(m.render_map[i - 1], v) << "RMAP decreases at " << i;
        }
        covered[v] = true;
        EXPECT_EQ(0, std::memcmp(m.render_vertices[i].position, m.vertices[v].position, 12)) << i;
        const float* n = m.render_vertices[i].normal;
        EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-6) << i;
        for (size_t j = i + 1; j < m.render_map.size() && m.render_map[j] == v; ++j)
            EXPECT_NE(0, std::memcmp(n, m.render_vertices[j].normal, 12)) << "render vertices " << i << " and " << j;
    }
    EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](bool c) { return c; }));
    for (size_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            ASSERT_LT(m.render_triangles[t].v[k], m.render_vertices.size());
            EXPECT_EQ(m.render_map[m.render_triangles[t].v[k]], m.triangles[t].v[k]) << t << "," << k;
        }
}

size_t count_flag(const inkbake::BakedMesh& m, uint32_t flag) {
    size_t n = 0;
    for (const auto& e : m.edges) n += (e.flags & flag) != 0;
    return n;
}

// Every corner of the cube shades with its face's normal, bit for bit.
void expect_flat_cube(const inkbake::BakedMesh& m) {
    ASSERT_EQ(m.vertices.size(), 8u);
    ASSERT_EQ(m.render_vertices.size(), 24u);  // three faces meet at each corner
    expect_render_contract(m);
    for (size_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            EXPECT_TRUE(same_bits(corner_normal(m, t, k), bake_test::cube_face_normal(m, m.triangles[t])))
                << "triangle " << t << " corner " << k;
    EXPECT_EQ(count_flag(m, emesh::kEdgeCrease), 12u);  // the cube's edges, not the diagonals
    EXPECT_EQ(m.stats.crease_edges, 12u);
    EXPECT_EQ(m.stats.hard_normal_edges, 12u);
    EXPECT_EQ(m.stats.split_vertices, 8u);
}

// Every corner of a bake_test::cylinder(): a cap corner (its triangle at one height) shades with
// +-Y, a side corner with the radial direction of its own position, within `tolerance`.
void expect_cylinder_normals(const inkbake::BakedMesh& m, double tolerance) {
    for (size_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const float* p = m.vertices[m.triangles[t].v[k]].position;
            const Vec3f got = corner_normal(m, t, k);
            auto height = [&](int c) { return m.vertices[m.triangles[t].v[c]].position[1]; };
            const bool cap = height(0) == height(1) && height(1) == height(2);
            const double l = std::hypot(double(p[0]), double(p[2]));
            const Vec3d want = cap ? Vec3d{0, p[1], 0} : Vec3d{p[0] / l, 0, p[2] / l};
            EXPECT_NEAR(got.x, want.x, tolerance) << t << "," << k;
            EXPECT_NEAR(got.y, want.y, tolerance) << t << "," << k;
            EXPECT_NEAR(got.z, want.z, tolerance) << t << "," << k;
        }
}

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/corner_normals_" + name; }

void write(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

inkbake::BakedMesh bake_file(const std::string& path) {
    inkbake::PolygonSoup soup;
    const inkbake::ImportError e = inkbake::import_any(path, soup);
    EXPECT_FALSE(e) << e.message;
    return bake_ok(std::move(soup));
}

// The render vertices as a sorted list of (position, normal) bytes: what two bakes of one
// surface must agree on whatever order their inputs list the corners in.
std::vector<std::array<float, 6>> render_set(const inkbake::BakedMesh& m) {
    std::vector<std::array<float, 6>> out;
    for (const emesh::Vertex& v : m.render_vertices) {
        std::array<float, 6> a;
        std::memcpy(a.data(), &v, sizeof v);
        out.push_back(a);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST(CornerNormals, CubeWithPerCornerNormalsGets24RenderVerticesWithItsFaceNormals) {
    inkbake::BakedMesh m = bake_ok(bake_test::cube_quads_with_face_normals());
    expect_flat_cube(m);
    // VERT keeps one normal per welded vertex for the outline, as before: the normalized sum of
    // its corners' given normals.
    std::vector<std::array<double, 3>> sum(m.vertices.size(), {0, 0, 0});
    for (const auto& t : m.triangles)
        for (uint32_t v : t.v) {
            const Vec3f n = bake_test::cube_face_normal(m, t);
            sum[v][0] += n.x, sum[v][1] += n.y, sum[v][2] += n.z;
        }
    for (size_t v = 0; v < m.vertices.size(); ++v) {
        const double l = std::sqrt(sum[v][0] * sum[v][0] + sum[v][1] * sum[v][1] + sum[v][2] * sum[v][2]);
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(m.vertices[v].normal[a], sum[v][a] / l, 1e-6) << v;
    }
}

TEST(CornerNormals, CubeWithoutNormalsAutoSmoothsToTheSameRenderVertices) {
    const inkbake::BakedMesh given = bake_ok(bake_test::cube_quads_with_face_normals());
    const inkbake::BakedMesh computed = bake_ok(bake_test::cube_quads());  // crease angle 40 < 90
    expect_flat_cube(computed);
    ASSERT_EQ(computed.render_vertices.size(), given.render_vertices.size());
    EXPECT_EQ(0, std::memcmp(computed.render_vertices.data(), given.render_vertices.data(),
                             given.render_vertices.size() * sizeof(emesh::Vertex)));
    EXPECT_EQ(computed.render_map, given.render_map);
    EXPECT_EQ(0, std::memcmp(computed.render_triangles.data(), given.render_triangles.data(),
                             given.render_triangles.size() * sizeof(emesh::Triangle)));
}

TEST(CornerNormals, CubeBelowTheCreaseAngleIsOneSmoothSurface) {
    inkbake::BakeOptions o;
    o.crease_angle_deg = 95;  // the cube's 90-degree edges are no creases
    const inkbake::BakedMesh m = bake_ok(bake_test::cube_quads(), o);
    EXPECT_TRUE(m.render_vertices.empty());
    EXPECT_TRUE(m.render_map.empty());
    EXPECT_TRUE(m.render_triangles.empty());
    EXPECT_EQ(m.stats.crease_edges, 0u);
    EXPECT_EQ(m.stats.render_vertices, 0u);
}

TEST(CornerNormals, CylinderWithNormalsHasSmoothSidesAndFlatCaps) {
    const int n = 16;
    const inkbake::BakedMesh m = bake_ok(bake_test::cylinder(n, true));
    ASSERT_EQ(m.vertices.size(), size_t(2 * n + 2));
    // Each rim position: one side render vertex and one cap render vertex; the centres one each.
    ASSERT_EQ(m.render_vertices.size(), size_t(4 * n + 2));
    expect_render_contract(m);
    expect_cylinder_normals(m, 1e-7);  // the given normals, normalized
    // The two rims: hard normal edges and 90-degree runs; the 22.5-degree side edges are smooth.
    EXPECT_EQ(m.stats.crease_edges, size_t(2 * n));
    EXPECT_EQ(m.stats.hard_normal_edges, size_t(2 * n));
    EXPECT_EQ(m.stats.run_crease_edges, size_t(2 * n));
    EXPECT_EQ(m.stats.split_vertices, size_t(2 * n));
}

TEST(CornerNormals, CylinderWithoutNormalsSplitsAtItsRimsAlone) {
    const int n = 32;
    const inkbake::BakedMesh m = bake_ok(bake_test::cylinder(n, false));
    ASSERT_EQ(m.render_vertices.size(), size_t(4 * n + 2));
    expect_render_contract(m);
    // A side corner's faces: two side quads, meeting it at 90 degrees each: the mean of their
    // normals, radial.
    expect_cylinder_normals(m, 1e-6);
    // Each rim edge (0.196 long) is shorter than the minimum run (0.2 radii = 0.283), but the rim
    // runs on around the cylinder, turning 11.25 degrees a vertex, and is kept whole.
    EXPECT_EQ(m.stats.run_crease_edges, size_t(2 * n));
    EXPECT_EQ(m.stats.crease_edges, size_t(2 * n));
}

TEST(CornerNormals, GltfCubeOfDuplicatedVerticesMatchesTheObjCube) {
    // The same cube twice: an OBJ with `vn` per corner, and a glTF primitive of 24 vertices, four
    // per face, each with its face's normal (as exporters write a hard-edged box).
    const float c[8][3] = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {-1, 1, 1}, {1, 1, 1}};
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    const float normals[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}};
    std::string obj;
    for (const auto& p : c) obj += "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
    for (const auto& n : normals) obj += "vn " + std::to_string(n[0]) + " " + std::to_string(n[1]) + " " + std::to_string(n[2]) + "\n";
    for (int f = 0; f < 6; ++f) {
        obj += "f";
        for (int k = 0; k < 4; ++k) obj += " " + std::to_string(quads[f][k] + 1) + "//" + std::to_string(f + 1);
        obj += "\n";
    }
    std::vector<float> positions, vertex_normals;
    std::vector<uint32_t> indices;
    for (int f = 0; f < 6; ++f) {
        for (int k = 0; k < 4; ++k) {
            positions.insert(positions.end(), c[quads[f][k]], c[quads[f][k]] + 3);
            vertex_normals.insert(vertex_normals.end(), normals[f], normals[f] + 3);
        }
        const uint32_t b = uint32_t(4 * f);
        indices.insert(indices.end(), {b, b + 1, b + 2, b, b + 2, b + 3});
    }
    std::string bin(reinterpret_cast<const char*>(positions.data()), positions.size() * 4);
    bin.append(reinterpret_cast<const char*>(vertex_normals.data()), vertex_normals.size() * 4);
    bin.append(reinterpret_cast<const char*>(indices.data()), indices.size() * 4);
    const std::string gltf = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1},"indices":2,"mode":4}]}],
      "buffers":[{"uri":"corner_normals_cube.bin","byteLength":720}],
      "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":288},{"buffer":0,"byteOffset":288,"byteLength":288},
                     {"buffer":0,"byteOffset":576,"byteLength":144}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":24,"type":"VEC3","min":[-1,-1,-1],"max":[1,1,1]},
                   {"bufferView":1,"componentType":5126,"count":24,"type":"VEC3"},
                   {"bufferView":2,"componentType":5125,"count":36,"type":"SCALAR"}]})";
    ASSERT_EQ(bin.size(), 720u);
    write(temp_path("cube.obj"), obj);
    write(temp_path("cube.bin"), bin);
    write(temp_path("cube.gltf"), gltf);
    const inkbake::BakedMesh from_obj = bake_file(temp_path("cube.obj"));
    const inkbake::BakedMesh from_gltf = bake_file(temp_path("cube.gltf"));
    for (const char* name : {"cube.obj", "cube.bin", "cube.gltf"}) unlink(temp_path(name).c_str());
    expect_flat_cube(from_obj);
    expect_flat_cube(from_gltf);
    EXPECT_EQ(render_set(from_obj), render_set(from_gltf));
}

TEST(CornerNormals, SmoothSphereHasNoRenderVerticesAndItsFileIgnoresTheMinimumRun) {
    // Without render vertices a file is what the bake wrote before them: CREASE the plain angle
    // rule, no new META key, whatever --crease-min-run says. A noisy sphere has edges above the
    // angle but no run; the plain angle rule (minimum 0) would make its noise hard edges.
    auto noisy_sphere = [] {
        inkbake::PolygonSoup s = bake_test::uv_sphere(32, 64);
        for (uint32_t i = 0; i < s.positions.size(); ++i) {
            const float f = 1.0f + 0.005f * float(int(i * 2654435761u >> 20) - 2048) / 2048.0f;
            s.positions[i] = {s.positions[i].x * f, s.positions[i].y * f, s.positions[i].z * f};
        }
        return s;
    };
    inkbake::BakeOptions defaults, longer, plain;
    longer.crease_min_run = 5;
    plain.crease_min_run = 0;
    std::vector<std::vector<uint8_t>> files;
    for (const inkbake::BakeOptions* o : {&defaults, &longer}) {
        const inkbake::BakedMesh m = bake_ok(noisy_sphere(), *o);
        EXPECT_TRUE(m.render_vertices.empty());
        EXPECT_GT(m.stats.angle_crease_edges, 0u);
        EXPECT_EQ(m.stats.crease_edges, m.stats.angle_crease_edges);  // the flags of the angle rule
        const std::string meta = inkbake::bake_metadata("sphere.obj", defaults, m);
        EXPECT_EQ(meta.find("crease_min_run"), std::string::npos) << meta;
        const std::string path = temp_path("sphere.emesh");
        ASSERT_FALSE(inkbake::write_baked(path, m, meta));
        std::ifstream in(path, std::ios::binary);
        files.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        unlink(path.c_str());
    }
    EXPECT_EQ(files[0], files[1]);
    const inkbake::BakedMesh faceted = bake_ok(noisy_sphere(), plain);
    EXPECT_FALSE(faceted.render_vertices.empty());
    // A finer, clean sphere has no edge above the angle at all.
    const inkbake::BakedMesh fine = bake_ok(bake_test::uv_sphere(24, 48));
    EXPECT_TRUE(fine.render_vertices.empty());
    EXPECT_EQ(fine.stats.angle_crease_edges, 0u);
}

TEST(CornerNormals, NormalsWithinATinyAngleShareARenderVertex) {
    // A sphere whose corners bring per-corner normals: at half the vertices one corner's normal is
    // tilted by 1e-4 rad (a UV seam's float noise is far less), below kSameNormalRad: no split.
    // Tilted by 0.05 rad instead, those vertices split in two.
    for (const double tilt : {1e-4, 0.05}) {
        inkbake::PolygonSoup s = bake_test::uv_sphere(12, 24);
        std::vector<uint32_t> corner_normal(s.corner_position.size());
        std::vector<bool> tilted(s.positions.size(), false);
        for (size_t c = 0; c < s.corner_position.size(); ++c) {
            const uint32_t p = s.corner_position[c];
            Vec3f n = s.positions[p];
            if (p % 2 == 0 && !tilted[p]) {  // the first corner of every even vertex
                tilted[p] = true;
                const double a = std::atan2(double(n.z), double(n.x)) + tilt, h = std::hypot(double(n.x), double(n.z));
                n = {float(h * std::cos(a)), n.y, float(h * std::sin(a))};
            }
            corner_normal[c] = uint32_t(s.normals.size());
            s.normals.push_back(n);
        }
        s.corner_normal = corner_normal;
        const size_t ring_vertices = 11 * 24;  // the poles have no direction to tilt about
        const inkbake::BakedMesh m = bake_ok(std::move(s));
        if (tilt < inkbake::kSameNormalRad) {
            EXPECT_TRUE(m.render_vertices.empty()) << tilt;
        } else {
            expect_render_contract(m);
            EXPECT_EQ(m.stats.split_vertices, ring_vertices / 2) << tilt;
            EXPECT_EQ(m.render_vertices.size(), m.vertices.size() + ring_vertices / 2);
        }
    }
}

TEST(CornerNormals, OrientationRepairKeepsEachCornersOwnNormal) {
    // The first quad listed backwards: the bake turns it round, and its corners keep the normals
    // their vertices came with.
    inkbake::PolygonSoup s = bake_test::cube_quads_with_face_normals();
    std::swap(s.corner_position[1], s.corner_position[3]);
    const inkbake::BakedMesh m = bake_ok(std::move(s));
    EXPECT_EQ(m.stats.flipped_triangles, 2u);
    expect_flat_cube(m);
}

TEST(CornerNormals, SubdividedCubeIsSmoothedOnTheRefinedSurface) {
    // Subdivision drops the given normals (they describe the coarse surface); the refined cube
    // keeps its sharp edges, so auto smooth finds them again and the faces stay flat.
    inkbake::BakeOptions o;
    o.subdivide_levels = 2;
    const inkbake::BakedMesh m = bake_ok(bake_test::cube_quads_with_face_normals(), o);
    EXPECT_EQ(m.stats.dropped_given_normals, 24u);
    expect_render_contract(m);
    for (size_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const Vec3f got = corner_normal(m, t, k), want = bake_test::cube_face_normal(m, m.triangles[t]);
            EXPECT_NEAR(got.x, want.x, 1e-6);
            EXPECT_NEAR(got.y, want.y, 1e-6);
            EXPECT_NEAR(got.z, want.z, 1e-6);
        }
    EXPECT_EQ(m.stats.crease_edges, 12u * 4);  // each cube edge in four pieces
}

TEST(CornerNormals, RenderVerticesDoNotDependOnTheThreadCount) {
    // Enough split vertices (two rims of 6000) for the work to be shared out.
    std::vector<inkbake::BakedMesh> bakes;
    for (const char* threads : {"1", "4"}) {
        setenv("INKFIN_THREADS", threads, 1);
        bakes.push_back(bake_ok(bake_test::cylinder(6000, false)));
    }
    unsetenv("INKFIN_THREADS");
    ASSERT_EQ(bakes[0].render_vertices.size(), size_t(4 * 6000 + 2));
    ASSERT_EQ(bakes[1].render_vertices.size(), bakes[0].render_vertices.size());
    EXPECT_EQ(0, std::memcmp(bakes[0].render_vertices.data(), bakes[1].render_vertices.data(),
                             bakes[0].render_vertices.size() * sizeof(emesh::Vertex)));
    EXPECT_EQ(bakes[0].render_map, bakes[1].render_map);
    EXPECT_EQ(0, std::memcmp(bakes[0].render_triangles.data(), bakes[1].render_triangles.data(),
                             bakes[0].render_triangles.size() * sizeof(emesh::Triangle)));
    EXPECT_EQ(0, std::memcmp(bakes[0].edges.data(), bakes[1].edges.data(), bakes[0].edges.size() * sizeof(emesh::Edge)));
}

TEST(CornerNormals, KeptDisagreeingWindingsGetTheRepairedCreasesAndNormals) {
    // --keep-orientation keeps a reversed quad's winding in TRIS (its edges INCONSISTENT), but
    // creases and corner normals are decided on the faces wound alike: the cube's, outward.
    inkbake::PolygonSoup s = bake_test::cube_quads();
    std::swap(s.corner_position[1], s.corner_position[3]);
    inkbake::BakeOptions keep;
    keep.fix_orientation = false;
    inkbake::PolygonSoup copy = s;
    const inkbake::BakedMesh kept = bake_ok(std::move(s), keep);
    const inkbake::BakedMesh repaired = bake_ok(std::move(copy));
    EXPECT_EQ(kept.stats.inconsistent_edges, 4u);
    expect_render_contract(kept);
    EXPECT_EQ(render_set(kept), render_set(repaired));
    ASSERT_EQ(kept.edges.size(), repaired.edges.size());
    for (size_t e = 0; e < kept.edges.size(); ++e)
        EXPECT_EQ(kept.edges[e].flags & emesh::kEdgeCrease, repaired.edges[e].flags & emesh::kEdgeCrease) << e;
    for (size_t t = 0; t < kept.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {  // each corner its face's outward normal, whichever way TRIS winds it
            const Vec3f want = bake_test::cube_face_normal(kept, kept.triangles[t]);
            EXPECT_TRUE(same_bits(corner_normal(kept, t, k), want)) << t << "," << k;
        }
}
