// testdata_test.cpp — the importers on real meshes and on other importers' bad inputs
// (../shared/testdata; see its INVENTORY.md). Skipped where that folder is absent.
#include <algorithm>
#include <cmath>
#include <set>

#include "import_test_support.h"

namespace inkbake::testing {
namespace {

struct Expected {
    const char* file;
    size_t positions;
    size_t polygons;
    const char* error = nullptr;  // substring of the message, when an error is the answer
    size_t warnings = 0;
};

Imported import_testdata(const std::string& relative) {
    Imported r;
    r.error = import_any(testdata(relative), r.soup);
    return r;
}

void expect(const Expected& e) {
    SCOPED_TRACE(e.file);
    Imported r = import_testdata(e.file);
    if (e.error != nullptr) {
        ASSERT_TRUE(r.error);
        EXPECT_EQ(r.error.kind, ImportError::invalid);
        EXPECT_NE(r.error.message.find(e.error), std::string::npos) << r.error.message;
        return;
    }
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.positions.size(), e.positions);
    EXPECT_EQ(r.soup.polygon_count(), e.polygons);
    EXPECT_EQ(r.soup.warnings.size(), e.warnings)
        << (r.soup.warnings.empty() ? "" : r.soup.warnings[0]);
    // Whatever the file, the soup is well formed.
    EXPECT_EQ(r.soup.face_offsets.back(), r.soup.corner_position.size());
    for (uint32_t p : r.soup.corner_position) ASSERT_LT(p, r.soup.positions.size());
    if (!r.soup.corner_normal.empty()) {
        ASSERT_EQ(r.soup.corner_normal.size(), r.soup.corner_position.size());
        for (uint32_t n : r.soup.corner_normal) {
            if (n != kNoNormal) {
                ASSERT_LT(n, r.soup.normals.size());
            }
        }
    }
}

TEST(Testdata, RealMeshesHaveTheirInventoryCounts) {
    INKFIN_REQUIRE_TESTDATA();
    const Expected real[] = {
        {"real/alligator.obj", 3208, 5981},
        {"real/beetle.obj", 1148, 2053},
        {"real/bun_zipper.ply", 35947, 69451},
        {"real/bunny.ply", 8171, 16301},
        {"real/camel_b.obj", 2032, 3576},
        {"real/cheburashka.obj", 6669, 13334},
        {"real/cow.obj", 2903, 5804},
        {"real/cube_no_bottom.obj", 25, 40},
        {"real/decimated-max.obj", 5272, 10540},
        {"real/demosthenes-low-res.obj", 8394, 16719},
        {"real/elephant.obj", 6034, 12064},
        {"real/homer.obj", 6002, 12000},
        {"real/horse_quad.obj", 2400, 2398},
        {"real/human_neutral.obj", 10475, 20908},
        {"real/mountain.obj", 25600, 50562},
        {"real/plane_holes.obj", 8519, 16747},
        {"real/quadknot.obj", 1440, 1440},
        {"real/spot.obj", 2930, 5856},
        {"real/stanford-bunny.obj", 35947, 69451},
        {"real/suzanne.obj", 507, 500},
        {"real/suzanne.ply", 1966, 500},
        {"real/sword-quad-dominant.obj", 22293, 22465},
        {"real/teapot.obj", 3644, 6320},
        {"real/woody.obj", 694, 1267},
    };
    for (const Expected& e : real) expect(e);
}

TEST(Testdata, RealMeshDetails) {
    INKFIN_REQUIRE_TESTDATA();
    Imported r = import_testdata("real/suzanne.obj");
    ASSERT_FALSE(r.error) << r.error.message;
    size_t quads = 0;
    for (size_t f = 0; f < r.soup.polygon_count(); ++f) {
        quads += r.soup.face_offsets[f + 1] - r.soup.face_offsets[f] == 4;
    }
    EXPECT_EQ(quads, 468u);
    EXPECT_EQ(r.soup.corner_normal.size(), r.soup.corner_position.size());
    EXPECT_EQ(std::count(r.soup.corner_normal.begin(), r.soup.corner_normal.end(), kNoNormal), 0);

    // The OBJ and the PLY of the same Stanford bunny read to the same positions and faces.
    Imported obj = import_testdata("real/stanford-bunny.obj");
    Imported ply = import_testdata("real/bun_zipper.ply");
    ASSERT_FALSE(obj.error || ply.error);
    EXPECT_EQ(obj.soup.corner_position, ply.soup.corner_position);
    ASSERT_EQ(obj.soup.positions.size(), ply.soup.positions.size());
    for (size_t i = 0; i < obj.soup.positions.size(); ++i) {  // the OBJ has 6 decimals
        ASSERT_NEAR(obj.soup.positions[i].x, ply.soup.positions[i].x, 1e-6) << i;
        ASSERT_NEAR(obj.soup.positions[i].y, ply.soup.positions[i].y, 1e-6) << i;
        ASSERT_NEAR(obj.soup.positions[i].z, ply.soup.positions[i].z, 1e-6) << i;
    }
}

TEST(Testdata, BadInputsGiveACleanErrorOrASensibleSoup) {
    INKFIN_REQUIRE_TESTDATA();
    const Expected bad[] = {
        {"bad/assimp/box_UTF16BE.obj", 8, 6},
        {"bad/assimp/box_longline.obj", 8, 6},
        {"bad/assimp/box_without_lineending.obj", 8, 6},
        {"bad/assimp/concave_polygon.obj", 64, 1},
        {"bad/assimp/cube_binary_header_with_RN_newline.ply", 8, 12},
        {"bad/assimp/cube_binary_starts_with_nl.ply", 8, 6},
        // Its list property sits in the vertex element, whose lines have no list lengths.
        {"bad/assimp/issue623.ply", 0, 0, "line 15: bad list length '7.941797' in vertex 0"},
        {"bad/assimp/multiple_spaces.obj", 4, 1},
        {"bad/assimp/number_formats.obj", 0, 0, "line 11: bad number '3.1+e2' in 'v'"},
        {"bad/assimp/only_a_part_of_vertexcolors.obj", 5, 3},
        {"bad/assimp/payload_JVN42386607", 0, 0, "line 2: format needs an encoding and a version"},
        {"bad/assimp/point_cloud.obj", 3, 0},
        {"bad/assimp/points.ply", 4, 0, nullptr, 1},
        {"bad/assimp/testline.obj", 8, 0, nullptr, 1},
        {"bad/assimp/testmixed.obj", 8, 6, nullptr, 2},
        {"bad/assimp/testpoints.obj", 8, 0, nullptr, 1},
        {"bad/draco/cube_att_partial.obj", 8, 12},
        {"bad/draco/cube_quads.obj", 8, 6},
        {"bad/draco/cube_quads.ply", 8, 6},
        {"bad/draco/deg_faces.obj", 6, 4},
        {"bad/draco/degenerate_mesh.obj", 3, 1},
        {"bad/draco/empty_name.obj", 3, 1},
        {"bad/draco/eof_test.obj", 3, 1},
        {"bad/draco/extra_vertex.obj", 10, 3},
        {"bad/draco/inf_nan.obj", 3, 1},
        {"bad/draco/multiple_isolated_triangles.obj", 15, 5},
        {"bad/draco/multiple_tetrahedrons.obj", 20, 20},
        {"bad/draco/non_manifold_wrap.obj", 10, 12},
        {"bad/draco/octagon.obj", 8, 1},
        {"bad/draco/test_lines.obj", 484, 0, nullptr, 1},
        {"bad/draco/test_nm.obj", 114, 170},
        {"bad/draco/test_wrong_attribute_mapping.obj", 3, 1, nullptr, 1},
        {"bad/draco/triangle_with_degenerate_tex_coords.obj", 3, 1},
        {"bad/tinyobjloader/catmark_torus_creases0.obj", 32, 32, nullptr, 2},
        {"bad/tinyobjloader/cornell_box.obj", 76, 18},
        {"bad/tinyobjloader/invalid-face-definition.obj", 8, 0, nullptr, 1},
        {"bad/tinyobjloader/issue-140-zero-face-idx.obj", 0, 0,
         "line 16: face index 0 (OBJ indices start at 1)"},
        {"bad/tinyobjloader/issue-161-inconsistent-f.obj", 8, 12},
        {"bad/tinyobjloader/issue-162-smoothing-group.obj", 8, 12},
        {"bad/tinyobjloader/issue-295-trianguation-failure.obj", 16, 14},
        {"bad/tinyobjloader/leading-decimal-dot-issue-201.obj", 3, 1},
        {"bad/tinyobjloader/leading-zero-in-exponent-notation-issue-210.obj", 3, 1},
        {"bad/tinyobjloader/line-prim.obj", 8, 0, nullptr, 1},
        {"bad/tinyobjloader/missing_material_file.obj", 76, 18},
        {"bad/tinyobjloader/no_material.obj", 76, 18},
        {"bad/tinyobjloader/points-prim.obj", 8, 0, nullptr, 1},
        {"bad/tinyobjloader/skin-weight.obj", 8, 6, nullptr, 1},
        {"bad/tinyobjloader/smoothing-group-two-squares.obj", 6, 2, nullptr, 1},
        {"bad/tinyobjloader/test-nan.obj", 76, 18},
    };
    for (const Expected& e : bad) expect(e);
}

TEST(Testdata, BadInputDetails) {
    INKFIN_REQUIRE_TESTDATA();
    Imported r = import_testdata("bad/assimp/box_UTF16BE.obj");
    ASSERT_FALSE(r.error) << r.error.message;
    for (size_t f = 0; f < 6; ++f)
        EXPECT_EQ(r.soup.face_offsets[f + 1] - r.soup.face_offsets[f], 4u);

    r = import_testdata(
        "bad/draco/inf_nan.obj");  // v inf nan +inf / v nan -nan -Inf / v 3.00 NaN -NaN
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.positions[0].x, INFINITY);
    EXPECT_TRUE(std::isnan(r.soup.positions[0].y));
    EXPECT_EQ(r.soup.positions[1].z, -INFINITY);
    EXPECT_EQ(r.soup.positions[2].x, 3.0f);

    r = import_testdata("bad/tinyobjloader/test-nan.obj");  // also MSVC's 1.#IND and 1.#INF
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_TRUE(std::isnan(r.soup.positions[2].x));
    EXPECT_EQ(r.soup.positions[3].y, -INFINITY);

    // The binary data of this file starts with a byte 0x0A, right after "end_header\n": only
    // one line break belongs to the header. The cube's corners take two values per axis.
    r = import_testdata("bad/assimp/cube_binary_starts_with_nl.ply");
    ASSERT_FALSE(r.error) << r.error.message;
    std::set<float> xs, ys, zs;
    for (const Vec3f& p : r.soup.positions) {
        xs.insert(p.x);
        ys.insert(p.y);
        zs.insert(p.z);
    }
    EXPECT_EQ(xs.size(), 2u);
    EXPECT_EQ(ys.size(), 2u);
    EXPECT_EQ(zs.size(), 2u);

    r = import_testdata("bad/assimp/cube_binary_header_with_RN_newline.ply");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(coordinates(r.soup.positions)[6], (std::vector<float>{1, 1, 1}));
    EXPECT_EQ(polygons(r.soup)[11], (std::vector<uint32_t>{3, 4, 0}));
}

TEST(Testdata, RealBinaryPlyCutAtEveryLength) {
    INKFIN_REQUIRE_TESTDATA();
    ScratchDir dir;
    for (const char* file : {"bad/assimp/cube_binary_header_with_RN_newline.ply",
                             "bad/assimp/cube_binary_starts_with_nl.ply"}) {
        const std::string bytes = read_all(testdata(file));
        ASSERT_FALSE(bytes.empty()) << file;
        for (size_t length = 0; length < bytes.size(); ++length) {
            Imported r = import_bytes(import_ply, dir, "cut.ply", bytes.substr(0, length));
            ASSERT_TRUE(r.error) << file << " cut at " << length;
            EXPECT_EQ(r.soup.polygon_count(), 0u);
        }
    }
}

// The security payload, and variants of it that get past its first problem.
TEST(Testdata, MalformedPlyPayloadVariants) {
    INKFIN_REQUIRE_TESTDATA();
    ScratchDir dir;
    const std::string payload = read_all(testdata("bad/assimp/payload_JVN42386607"));
    ASSERT_FALSE(payload.empty());
    std::string versioned = payload;
    versioned.replace(versioned.find("format ascii\n"), 13, "format ascii 1.0\n");
    Imported r = import_bytes(import_ply, dir, "p.ply", versioned);
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.message, "line 6: second element 'vertex' (the first is on line 3)");

    std::string single = versioned;  // drop the first vertex element
    const size_t first = single.find("element vertex 7\n");
    single.erase(first, single.find("element vertex 9\n") - first);
    r = import_bytes(import_ply, dir, "p.ply", single);
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.kind, ImportError::invalid);
    EXPECT_EQ(r.soup.polygon_count(), 0u);
}

// Every non-glTF file under bad/ through the dispatcher: an error or a soup, never a crash.
TEST(Testdata, EveryBadFileThroughImportAny) {
    INKFIN_REQUIRE_TESTDATA();
    size_t files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(testdata("bad"))) {
        if (!entry.is_regular_file()) continue;
        const std::string extension = entry.path().extension().string();
        if (extension == ".gltf" || extension == ".glb") continue;  // the glTF tests' job
        PolygonSoup soup;
        ImportError error = import_any(entry.path().string(), soup);
        if (!error) {
            EXPECT_EQ(soup.face_offsets.back(), soup.corner_position.size());
        }
        ++files;
    }
    EXPECT_GT(files, 50u);
}

}  // namespace
}  // namespace inkbake::testing
