// gltf_samples_test.cpp — real sample models from ../shared/testdata/gltf: counts, world
// transforms, normals, embedded and external buffers, Draco, skinned and animated models.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "gltf_test_support.h"

namespace gltf_test {
namespace {

float dot(const Vec3f& a, const Vec3f& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
float length(const Vec3f& v) { return std::sqrt(dot(v, v)); }

struct Bounds {
    Vec3f min{INFINITY, INFINITY, INFINITY}, max{-INFINITY, -INFINITY, -INFINITY};
};

Bounds bounds_of(const PolygonSoup& soup) {
    Bounds b;
    for (const Vec3f& p : soup.positions) {
        b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y), std::min(b.min.z, p.z)};
        b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y), std::max(b.max.z, p.z)};
    }
    return b;
}

void expect_bounds(const PolygonSoup& soup, Vec3f min, Vec3f max, float tolerance) {
    const Bounds b = bounds_of(soup);
    EXPECT_NEAR(b.min.x, min.x, tolerance);
    EXPECT_NEAR(b.min.y, min.y, tolerance);
    EXPECT_NEAR(b.min.z, min.z, tolerance);
    EXPECT_NEAR(b.max.x, max.x, tolerance);
    EXPECT_NEAR(b.max.y, max.y, tolerance);
    EXPECT_NEAR(b.max.z, max.z, tolerance);
}

// For a convex model around `center`: every triangle's winding faces away from the center.
void expect_outward_winding(const PolygonSoup& soup, Vec3f center) {
    size_t inward = 0;
    for (const auto& t : triangles_of(soup)) {
        const Vec3f centroid{(t[0].x + t[1].x + t[2].x) / 3 - center.x,
                             (t[0].y + t[1].y + t[2].y) / 3 - center.y,
                             (t[0].z + t[1].z + t[2].z) / 3 - center.z};
        if (dot(face_normal(t), centroid) <= 0) ++inward;
    }
    EXPECT_EQ(inward, 0u) << "triangles wound inward";
}

// Given normals: one per corner, unit length, on the side the winding faces.
void expect_normals_agree_with_winding(const PolygonSoup& soup) {
    ASSERT_EQ(soup.corner_normal.size(), soup.corner_position.size());
    size_t disagreeing = 0;
    const auto triangles = triangles_of(soup);
    for (size_t i = 0; i < triangles.size(); ++i) {
        const Vec3f winding = face_normal(triangles[i]);
        for (uint32_t c = soup.face_offsets[i]; c < soup.face_offsets[i + 1]; ++c) {
            ASSERT_LT(soup.corner_normal[c], soup.normals.size());
            const Vec3f n = soup.normals[soup.corner_normal[c]];
            EXPECT_NEAR(length(n), 1.0f, 1e-5f);
            if (dot(n, winding) <= 0) ++disagreeing;
        }
    }
    EXPECT_EQ(disagreeing, 0u) << "corners whose normal points against the winding";
}

TEST(GltfSamples, BoxGlbHas24PositionsAnd12Triangles) {
    SKIP_WITHOUT_TESTDATA("gltf/Box.glb");
    const Imported box = import_path(testdata("gltf/Box.glb"));
    ASSERT_FALSE(box.error) << box.error.message;
    EXPECT_EQ(box.soup.positions.size(), 24u);
    EXPECT_EQ(box.soup.polygon_count(), 12u);
    EXPECT_EQ(box.soup.normals.size(), 24u);
    // The root node turns the box -90 degrees about X; a cube of side 1 stays one.
    expect_bounds(box.soup, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, 1e-6f);
    expect_outward_winding(box.soup, {0, 0, 0});
    expect_normals_agree_with_winding(box.soup);
    EXPECT_TRUE(has_warning(box.soup, "materials ignored: only geometry is baked"))
        << all_warnings(box.soup);
}

// Triangles as position triples on a grid fine enough to tell the box's corners apart and
// coarse enough to absorb Draco's quantization; each rotated to start at its smallest corner,
// which keeps the winding.
using GridPoint = std::tuple<long, long, long>;
using GridTriangle = std::array<GridPoint, 3>;

std::vector<GridTriangle> welded_triangles(const PolygonSoup& soup, float grid) {
    std::vector<GridTriangle> result;
    for (const auto& t : triangles_of(soup)) {
        GridTriangle g;
        for (int i = 0; i < 3; ++i) {
            g[size_t(i)] = {std::lround(t[size_t(i)].x / grid), std::lround(t[size_t(i)].y / grid),
                            std::lround(t[size_t(i)].z / grid)};
        }
        std::rotate(g.begin(), std::min_element(g.begin(), g.end()), g.end());
        result.push_back(g);
    }
    std::sort(result.begin(), result.end());
    return result;
}

TEST(GltfSamples, BoxDracoGivesTheTrianglesOfBox) {
    SKIP_WITHOUT_TESTDATA("gltf/Box_Draco.glb");
    const Imported plain = import_path(testdata("gltf/Box.glb"));
    const Imported draco = import_path(testdata("gltf/Box_Draco.glb"));
    ASSERT_FALSE(plain.error) << plain.error.message;
    ASSERT_FALSE(draco.error) << draco.error.message;
    EXPECT_EQ(draco.soup.polygon_count(), 12u);
    EXPECT_EQ(welded_triangles(draco.soup, 1e-3f), welded_triangles(plain.soup, 1e-3f));
    expect_normals_agree_with_winding(draco.soup);
    // No spurious message about the index accessor that has no bufferView.
    for (const std::string& warning : draco.soup.warnings) {
        EXPECT_EQ(warning.find("bufferView"), std::string::npos) << warning;
    }
}

TEST(GltfSamples, BoxMetaDracoExternalBufferWithTranslatedParent) {
    SKIP_WITHOUT_TESTDATA("gltf/BoxMetaDraco/BoxMetaDraco.gltf");
    const Imported box = import_path(testdata("gltf/BoxMetaDraco/BoxMetaDraco.gltf"));
    ASSERT_FALSE(box.error) << box.error.message;
    EXPECT_EQ(box.soup.polygon_count(), 12u);
    // The parent node translates by (0, 0, 2).
    const Bounds b = bounds_of(box.soup);
    EXPECT_NEAR((b.min.z + b.max.z) / 2, 2.0f, 1e-3f);
    expect_outward_winding(box.soup, {(b.min.x + b.max.x) / 2, (b.min.y + b.max.y) / 2, 2.0f});
    expect_normals_agree_with_winding(box.soup);
}

TEST(GltfSamples, EmbeddedBase64Buffers) {
    SKIP_WITHOUT_TESTDATA("gltf/BoxTextured-glTF-Embedded/BoxTextured.gltf");
    const Imported box = import_path(testdata("gltf/BoxTextured-glTF-Embedded/BoxTextured.gltf"));
    ASSERT_FALSE(box.error) << box.error.message;
    EXPECT_EQ(box.soup.positions.size(), 24u);
    EXPECT_EQ(box.soup.polygon_count(), 12u);
    expect_outward_winding(box.soup, {0, 0, 0});
    expect_normals_agree_with_winding(box.soup);
    EXPECT_TRUE(has_warning(box.soup, "materials, textures ignored: only geometry is baked"))
        << all_warnings(box.soup);
}

TEST(GltfSamples, ExternalBufferWithMorphTargetsAndAnimation) {
    SKIP_WITHOUT_TESTDATA("gltf/AnimatedMorphCube/AnimatedMorphCube.gltf");
    const Imported cube = import_path(testdata("gltf/AnimatedMorphCube/AnimatedMorphCube.gltf"));
    ASSERT_FALSE(cube.error) << cube.error.message;
    EXPECT_EQ(cube.soup.positions.size(), 24u);
    EXPECT_EQ(cube.soup.polygon_count(), 12u);
    // A cube of half-size 0.01, turned 180 degrees about (0, 1, -1) and scaled by 100; its
    // default weights are 0, so the rest pose is the base shape. The targets and the clip are
    // kept (the bake's tests check what becomes of them).
    expect_bounds(cube.soup, {-1, -1, -1}, {1, 1, 1}, 1e-4f);
    expect_outward_winding(cube.soup, {0, 0, 0});
    expect_normals_agree_with_winding(cube.soup);
    ASSERT_TRUE(cube.soup.animation) << all_warnings(cube.soup);
    EXPECT_FALSE(has_warning(cube.soup, "ignored: baked")) << all_warnings(cube.soup);
}

TEST(GltfSamples, FoxHasNoNormalsAndNoIndices) {
    SKIP_WITHOUT_TESTDATA("gltf/Fox.glb");
    const Imported fox = import_path(testdata("gltf/Fox.glb"));
    ASSERT_FALSE(fox.error) << fox.error.message;
    EXPECT_EQ(fox.soup.positions.size(), 1728u);
    EXPECT_EQ(fox.soup.polygon_count(), 576u);
    EXPECT_TRUE(fox.soup.normals.empty());
    EXPECT_TRUE(fox.soup.corner_normal.empty());  // kNoNormal throughout, stored as nothing
    // Non-indexed: the corners are the vertices in order.
    for (uint32_t c = 0; c < fox.soup.corner_position.size(); ++c) {
        ASSERT_EQ(fox.soup.corner_position[c], c);
    }
    // The skin and the clips are kept (soup.animation), no longer ignored with a warning.
    EXPECT_TRUE(fox.soup.animation) << all_warnings(fox.soup);
    EXPECT_FALSE(has_warning(fox.soup, "ignored: baked")) << all_warnings(fox.soup);
}

TEST(GltfSamples, CountsOfTheOtherSamples) {
    struct Sample {
        const char* file;
        size_t positions, triangles;
        bool normals;
    };
    const Sample samples[] = {
        {"gltf/Duck.glb", 2399, 4212, true},
        {"gltf/RiggedSimple.glb", 960, 892, true},
        {"gltf/monkey.glb", 1966, 968, true},
        {"gltf/simple_skin.gltf", 10, 8, false},
    };
    for (const Sample& sample : samples) {
        if (!file_exists(testdata(sample.file))) continue;
        SCOPED_TRACE(sample.file);
        const Imported model = import_path(testdata(sample.file));
        ASSERT_FALSE(model.error) << model.error.message;
        EXPECT_EQ(model.soup.positions.size(), sample.positions);
        EXPECT_EQ(model.soup.polygon_count(), sample.triangles);
        EXPECT_EQ(model.soup.normals.size(), sample.normals ? sample.positions : 0);
        for (const Vec3f& p : model.soup.positions) {
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
        }
    }
}

TEST(GltfSamples, DuckIsScaledByItsRootAndItsCameraIgnored) {
    SKIP_WITHOUT_TESTDATA("gltf/Duck.glb");
    const Imported duck = import_path(testdata("gltf/Duck.glb"));
    ASSERT_FALSE(duck.error) << duck.error.message;
    // The root node scales the duck (about 150 units across in the mesh) by 0.01.
    const Bounds b = bounds_of(duck.soup);
    EXPECT_GT(b.max.x - b.min.x, 1.0f);
    EXPECT_LT(b.max.x - b.min.x, 3.0f);
    EXPECT_TRUE(has_warning(duck.soup, "cameras")) << all_warnings(duck.soup);
}

TEST(GltfSamples, ImportAppendsToWhatTheSoupHolds) {
    SKIP_WITHOUT_TESTDATA("gltf/Box.glb");
    PolygonSoup soup;
    ASSERT_FALSE(inkbake::import_gltf(testdata("gltf/Box.glb"), soup));
    ASSERT_FALSE(inkbake::import_gltf(testdata("gltf/Box.glb"), soup));
    EXPECT_EQ(soup.positions.size(), 48u);
    EXPECT_EQ(soup.polygon_count(), 24u);
    EXPECT_EQ(*std::min_element(soup.corner_position.begin() + 36, soup.corner_position.end()),
              24u);
    EXPECT_EQ(*std::min_element(soup.corner_normal.begin() + 36, soup.corner_normal.end()), 24u);
}

}  // namespace
}  // namespace gltf_test
