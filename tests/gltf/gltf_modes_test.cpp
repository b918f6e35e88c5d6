// gltf_modes_test.cpp — primitive modes: the glTF-Asset-Generator's Mesh_PrimitiveMode files,
// and strips and fans written here, checked for the triangles they make and their winding.
#include <gtest/gtest.h>

#include <cmath>

#include "gltf_test_support.h"

namespace gltf_test {
namespace {

// Each file draws the square [-0.5, 0.5]^2 at z = 0, facing the viewer on +Z.
TEST(GltfModes, AssetGeneratorTriangleModesMakeTheSquareFacingPlusZ) {
    for (const char* number : {"04", "05", "06", "11", "12"}) {
        const std::string file =
            std::string("bad/glTF-Asset-Generator/Mesh_PrimitiveMode_") + number + ".gltf";
        if (!file_exists(testdata(file))) continue;
        SCOPED_TRACE(file);
        const Imported square = import_path(testdata(file));
        ASSERT_FALSE(square.error) << square.error.message;
        ASSERT_EQ(square.soup.polygon_count(), 2u);
        float area = 0;
        for (const auto& t : triangles_of(square.soup)) {
            const Vec3f n = face_normal(t);
            EXPECT_NEAR(n.x, 0.0f, 1e-6f);
            EXPECT_NEAR(n.y, 0.0f, 1e-6f);
            EXPECT_GT(n.z, 0.0f) << "triangle faces away from +Z";
            area += n.z / 2;
        }
        EXPECT_NEAR(area, 1.0f, 1e-6f);
        EXPECT_TRUE(square.soup.warnings.empty()) << all_warnings(square.soup);
    }
}

TEST(GltfModes, PointAndLineModesAreSkippedWithOneWarning) {
    const struct {
        const char* number;
        const char* warning;
    } cases[] = {{"00", "skipped 1 primitive of mode POINTS"},
                 {"01", "skipped 1 primitive of mode LINES"},
                 {"02", "skipped 1 primitive of mode LINE_LOOP"},
                 {"03", "skipped 1 primitive of mode LINE_STRIP"}};
    for (const auto& c : cases) {
        const std::string file =
            std::string("bad/glTF-Asset-Generator/Mesh_PrimitiveMode_") + c.number + ".gltf";
        if (!file_exists(testdata(file))) continue;
        SCOPED_TRACE(file);
        const Imported lines = import_path(testdata(file));
        ASSERT_FALSE(lines.error) << lines.error.message;
        EXPECT_EQ(lines.soup.polygon_count(), 0u);
        EXPECT_EQ(lines.soup.positions.size(), 0u);
        ASSERT_EQ(lines.soup.warnings.size(), 1u) << all_warnings(lines.soup);
        EXPECT_EQ(lines.soup.warnings[0], c.warning);
    }
}

// A document with one primitive of `mode` over `xyz`, with `indices` unless empty.
Json primitive_document(int mode, const std::vector<float>& xyz,
                        const std::vector<uint32_t>& indices = {}) {
    Json doc = {{"asset", {{"version", "2.0"}}}, {"nodes", Json::array({{{"mesh", 0}}})}};
    BufferBuilder buffer(doc);
    Json primitive = {{"attributes", {{"POSITION", buffer.add_vec3(xyz)}}}, {"mode", mode}};
    if (!indices.empty()) primitive["indices"] = buffer.add_indices(indices, 5123);
    doc["meshes"] = Json::array({{{"primitives", Json::array({primitive})}}});
    buffer.finish_embedded();
    return doc;
}

void expect_all_face(const PolygonSoup& soup, float z_sign) {
    for (const auto& t : triangles_of(soup)) {
        const Vec3f n = face_normal(t);
        EXPECT_GT(n.z * z_sign, 0.0f) << "a triangle faces the wrong way";
    }
}

TEST(GltfModes, StripAlternatesItsWindingSoAllTrianglesFaceOneWay) {
    TempDir dir;
    // A zig-zag ribbon along +X: bottom, top, bottom, top ... gives counter-clockwise first.
    const std::vector<float> ribbon = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1,
                                       0, 2, 0, 0, 2, 1, 0, 3, 0, 0};
    const Imported strip = import_document(dir, primitive_document(5, ribbon));
    ASSERT_FALSE(strip.error) << strip.error.message;
    EXPECT_EQ(strip.soup.polygon_count(), 5u);  // n - 2
    expect_all_face(strip.soup, -1.0f);         // (0,0) (0,1) (1,0) turns clockwise seen from +Z
    const Imported indexed = import_document(dir, primitive_document(5, ribbon, {6, 5, 4, 3, 2}));
    ASSERT_FALSE(indexed.error) << indexed.error.message;
    EXPECT_EQ(indexed.soup.polygon_count(), 3u);
    expect_all_face(indexed.soup, 1.0f);  // read backwards, the ribbon turns the other way
}

TEST(GltfModes, FanTurnsAroundItsFirstVertex) {
    TempDir dir;
    std::vector<float> fan = {0, 0, 0};
    for (int i = 0; i <= 6; ++i) {
        fan.insert(fan.end(), {std::cos(float(i)), std::sin(float(i)), 0.0f});  // counter-clockwise
    }
    const Imported result = import_document(dir, primitive_document(6, fan));
    ASSERT_FALSE(result.error) << result.error.message;
    ASSERT_EQ(result.soup.polygon_count(), 6u);
    expect_all_face(result.soup, 1.0f);
    for (size_t i = 0; i < result.soup.polygon_count(); ++i) {
        // Every triangle uses the center, vertex 0.
        const auto* corners = &result.soup.corner_position[result.soup.face_offsets[i]];
        EXPECT_TRUE(corners[0] == 0 || corners[1] == 0 || corners[2] == 0);
    }
}

TEST(GltfModes, LeftoverVerticesAreReported) {
    TempDir dir;
    const std::vector<float> four = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    const Imported triangles = import_document(dir, primitive_document(4, four));
    ASSERT_FALSE(triangles.error) << triangles.error.message;
    EXPECT_EQ(triangles.soup.polygon_count(), 1u);
    EXPECT_TRUE(has_warning(triangles.soup,
                            "mesh 0 primitive 0: 4 vertices are not a whole number of triangles; "
                            "the last 1 ignored"))
        << all_warnings(triangles.soup);

    const Imported short_strip = import_document(dir, primitive_document(5, {0, 0, 0, 1, 0, 0}));
    ASSERT_FALSE(short_strip.error) << short_strip.error.message;
    EXPECT_EQ(short_strip.soup.polygon_count(), 0u);
    EXPECT_TRUE(has_warning(short_strip.soup, "a TRIANGLE_STRIP of 2 vertices makes no triangle"))
        << all_warnings(short_strip.soup);
}

TEST(GltfModes, ModeOutsideTheSpecificationIsAnError) {
    TempDir dir;
    for (int mode : {7, -1, 100}) {
        const Imported result =
            import_document(dir, primitive_document(mode, {0, 0, 0, 1, 0, 0, 0, 1, 0}));
        EXPECT_EQ(result.error.kind, ImportError::invalid);
        EXPECT_EQ(result.error.message, "mesh 0 primitive 0: mode " + std::to_string(mode) +
                                            " is not a glTF primitive mode");
    }
}

TEST(GltfModes, PrimitiveWithoutPositionsIsSkipped) {
    TempDir dir;
    Json doc = one_triangle_document();
    doc["meshes"][0]["primitives"].push_back({{"attributes", {{"NORMAL", 0}}}});
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 1u);
    EXPECT_TRUE(has_warning(result.soup, "mesh 0 primitive 1 has no POSITION attribute: skipped"))
        << all_warnings(result.soup);
}

TEST(GltfModes, SkippedModesAreCountedPerMode) {
    TempDir dir;
    Json doc = {{"asset", {{"version", "2.0"}}},
                {"nodes", Json::array({{{"mesh", 0}}, {{"mesh", 0}}})}};
    BufferBuilder buffer(doc);
    const int position = buffer.add_vec3({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
    Json primitives = Json::array();
    for (int mode : {1, 1, 0, 4, 1}) {
        primitives.push_back({{"attributes", {{"POSITION", position}}}, {"mode", mode}});
    }
    doc["meshes"] = Json::array({{{"primitives", primitives}}});
    buffer.finish_embedded();
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 2u);  // one triangle, in two nodes
    // Counted once per primitive of the file, however many nodes show the mesh.
    EXPECT_TRUE(has_warning(result.soup, "skipped 1 primitive of mode POINTS"))
        << all_warnings(result.soup);
    EXPECT_TRUE(has_warning(result.soup, "skipped 3 primitives of mode LINES"))
        << all_warnings(result.soup);
}

}  // namespace
}  // namespace gltf_test
