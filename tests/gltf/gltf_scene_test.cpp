// gltf_scene_test.cpp — node transforms and the scene graph, on documents written here: one
// mesh shown by several nodes (translated, rotated, scaled, in a hierarchy, mirrored), scene
// selection, and every way a node graph can be broken.
#include <gtest/gtest.h>

#include <cmath>

#include "gltf_test_support.h"

namespace gltf_test {
namespace {

// A tetrahedron A(0,0,0) B(1,0,0) C(0,1,0) D(0,0,1), not indexed, faces wound outward, each
// vertex carrying its face's normal: vertex 0 is A, 1 is C, 2 is B, 5 is D.
const std::vector<float> kTetrahedron = {0, 0, 0, 0, 1, 0, 1, 0, 0,   // A C B, normal -Z
                                         0, 0, 0, 1, 0, 0, 0, 0, 1,   // A B D, normal -Y
                                         0, 0, 0, 0, 0, 1, 0, 1, 0,   // A D C, normal -X
                                         1, 0, 0, 0, 1, 0, 0, 0, 1};  // B C D, normal +(1,1,1)
constexpr size_t kA = 0, kB = 2, kC = 1, kD = 5, kVertices = 12;

std::vector<float> tetrahedron_normals() {
    const float k = 1 / std::sqrt(3.0f);
    std::vector<float> normals;
    for (const std::array<float, 3>& n :
         std::vector<std::array<float, 3>>{{0, 0, -1}, {0, -1, 0}, {-1, 0, 0}, {k, k, k}}) {
        for (int corner = 0; corner < 3; ++corner) {
            normals.insert(normals.end(), n.begin(), n.end());
        }
    }
    return normals;
}

// A document whose mesh 0 is the tetrahedron; the caller adds nodes and scenes.
Json tetrahedron_document() {
    Json doc = {{"asset", {{"version", "2.0"}}}};
    BufferBuilder buffer(doc);
    const int position = buffer.add_vec3(kTetrahedron);
    const int normal = buffer.add_vec3(tetrahedron_normals());
    doc["meshes"] = Json::array(
        {{{"primitives",
           Json::array({{{"attributes", {{"POSITION", position}, {"NORMAL", normal}}}}})}}});
    buffer.finish_embedded();
    return doc;
}

void expect_point(const Vec3f& actual, Vec3f expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-5f);
    EXPECT_NEAR(actual.y, expected.y, 1e-5f);
    EXPECT_NEAR(actual.z, expected.z, 1e-5f);
}

float dot(const Vec3f& a, const Vec3f& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

Vec3f normalized(Vec3f v) {
    const float length = std::sqrt(dot(v, v));
    return {v.x / length, v.y / length, v.z / length};
}

// Instance k occupies positions [12k, 12k + 12) and triangles [4k, 4k + 4).
void expect_outward_with_matching_normals(const PolygonSoup& soup, size_t instance) {
    SCOPED_TRACE("instance " + std::to_string(instance));
    const Vec3f* p = &soup.positions[instance * kVertices];
    const Vec3f center{(p[kA].x + p[kB].x + p[kC].x + p[kD].x) / 4,
                       (p[kA].y + p[kB].y + p[kC].y + p[kD].y) / 4,
                       (p[kA].z + p[kB].z + p[kC].z + p[kD].z) / 4};
    const auto triangles = triangles_of(soup);
    for (size_t t = instance * 4; t < instance * 4 + 4; ++t) {
        const Vec3f winding = face_normal(triangles[t]);
        const Vec3f centroid{
            (triangles[t][0].x + triangles[t][1].x + triangles[t][2].x) / 3 - center.x,
            (triangles[t][0].y + triangles[t][1].y + triangles[t][2].y) / 3 - center.y,
            (triangles[t][0].z + triangles[t][1].z + triangles[t][2].z) / 3 - center.z};
        EXPECT_GT(dot(winding, centroid), 0.0f) << "triangle " << t << " is wound inward";
        // The given normal, carried by the inverse transpose, is the face's true normal again
        // even under non-uniform scale (a plain matrix-times-normal would tilt it).
        const Vec3f expected = normalized(winding);
        for (uint32_t c = soup.face_offsets[t]; c < soup.face_offsets[t + 1]; ++c) {
            const Vec3f n = soup.normals[soup.corner_normal[c]];
            EXPECT_NEAR(n.x, expected.x, 1e-5f);
            EXPECT_NEAR(n.y, expected.y, 1e-5f);
            EXPECT_NEAR(n.z, expected.z, 1e-5f);
        }
    }
}

TEST(GltfScene, OneMeshShownByTranslatedRotatedScaledMirroredAndNestedNodes) {
    Json doc = tetrahedron_document();
    const double s = std::sqrt(0.5);
    doc["nodes"] = Json::array({
        {{"mesh", 0}, {"translation", {10, 0, 0}}},                                       // 0
        {{"rotation", {0, 0, s, s}}, {"scale", {2, 1, 1}}, {"children", {2}}},            // 1
        {{"mesh", 0}, {"translation", {0, 5, 0}}},                                        // 2
        {{"mesh", 0}, {"scale", {-1, 1, 1}}, {"translation", {-10, 0, 0}}},               // 3
        {{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0.5, 0, 0, 0, -20, 1}}},  // 4
        {{"scale", {-1, 1, 1}}, {"children", {6}}},                                       // 5
        {{"mesh", 0}, {"scale", {1, 1, -1}}, {"translation", {0, 0, 30}}},                // 6
    });
    doc["scenes"] = Json::array({{{"nodes", {0, 1, 3, 4, 5}}}});
    TempDir dir;
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    const PolygonSoup& soup = result.soup;
    ASSERT_EQ(soup.positions.size(), 5 * kVertices);
    ASSERT_EQ(soup.polygon_count(), 5 * 4u);
    ASSERT_EQ(soup.normals.size(), 5 * kVertices);

    auto at = [&](size_t instance, size_t vertex) {
        return soup.positions[instance * kVertices + vertex];
    };
    // Node 0: translated by (10, 0, 0).
    expect_point(at(0, kA), {10, 0, 0});
    expect_point(at(0, kB), {11, 0, 0});
    expect_point(at(0, kD), {10, 0, 1});
    // Node 2 under node 1: p -> R S (p + (0, 5, 0)), R a quarter turn about +Z, S = (2, 1, 1).
    expect_point(at(1, kA), {-5, 0, 0});
    expect_point(at(1, kB), {-5, 2, 0});
    expect_point(at(1, kC), {-6, 0, 0});
    expect_point(at(1, kD), {-5, 0, 1});
    // Node 3: mirrored in X, then translated.
    expect_point(at(2, kB), {-11, 0, 0});
    expect_point(at(2, kC), {-10, 1, 0});
    // Node 4: a matrix scaling (1, 3, 0.5) and translating by (0, 0, -20).
    expect_point(at(3, kC), {0, 3, -20});
    expect_point(at(3, kD), {0, 0, -19.5f});
    // Node 6 under node 5: mirrored twice (a half turn, not a mirror); its translation is
    // applied after its own scale and before its parent's.
    expect_point(at(4, kB), {-1, 0, 30});
    expect_point(at(4, kD), {0, 0, 29});

    for (size_t instance = 0; instance < 5; ++instance) {
        expect_outward_with_matching_normals(soup, instance);
    }
}

TEST(GltfScene, MirroredNodeReversesTheCornerOrder) {
    Json doc = tetrahedron_document();
    doc["nodes"] = Json::array({{{"mesh", 0}}, {{"mesh", 0}, {"scale", {1, -1, 1}}}});
    doc["scenes"] = Json::array({{{"nodes", {0, 1}}}});
    TempDir dir;
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    const auto& corners = result.soup.corner_position;
    ASSERT_EQ(corners.size(), 24u);
    // First triangle A C B as stored; mirrored, the same triangle reads A B C.
    EXPECT_EQ(corners[0], 0u);
    EXPECT_EQ(corners[1], 1u);
    EXPECT_EQ(corners[2], 2u);
    EXPECT_EQ(corners[12], 12u + 0);
    EXPECT_EQ(corners[13], 12u + 2);
    EXPECT_EQ(corners[14], 12u + 1);
    EXPECT_EQ(result.soup.corner_normal[13], 12u + 2);  // normals follow their corners
}

Json scene_document(const Json& nodes, const Json& scenes) {
    Json doc = one_triangle_document();
    doc["nodes"] = nodes;
    if (scenes.is_null()) {
        doc.erase("scenes");
    } else {
        doc["scenes"] = scenes;
    }
    return doc;
}

float x_of_first_position(const Imported& result) { return result.soup.positions.at(0).x; }

TEST(GltfScene, DefaultSceneIsSceneElseSceneZero) {
    TempDir dir;
    const Json nodes = Json::array(
        {{{"mesh", 0}, {"translation", {1, 0, 0}}}, {{"mesh", 0}, {"translation", {2, 0, 0}}}});
    const Json scenes = Json::array({{{"nodes", {0}}}, {{"nodes", {1}}}});

    Json doc = scene_document(nodes, scenes);
    Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 1u);
    EXPECT_EQ(x_of_first_position(result), 1.0f);

    doc["scene"] = 1;
    result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 1u);
    EXPECT_EQ(x_of_first_position(result), 2.0f);

    doc["scene"] = 2;
    result = import_document(dir, doc);
    EXPECT_EQ(result.error.kind, ImportError::invalid);
    EXPECT_EQ(result.error.message, "scene 2 out of range (2 scenes)");
}

TEST(GltfScene, WithoutScenesEveryRootNodeIsShownOnce) {
    TempDir dir;
    // Node 1 is node 0's child: shown through node 0 only.
    const Json nodes = Json::array({{{"mesh", 0}, {"children", {1}}},
                                    {{"mesh", 0}, {"translation", {5, 0, 0}}},
                                    {{"mesh", 0}, {"translation", {9, 0, 0}}}});
    const Imported result = import_document(dir, scene_document(nodes, nullptr));
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 3u);
    EXPECT_EQ(result.soup.positions[0].x, 0.0f);
    EXPECT_EQ(result.soup.positions[3].x, 5.0f);
    EXPECT_EQ(result.soup.positions[6].x, 9.0f);
}

// glTF 2.0: a skinned mesh is placed by its joints (global transform times inverse bind
// matrix), its own node's transform ignored. Here the joint is an untransformed node 1 without
// inverse bind matrices: the mesh stays where its vertices are, whatever node 0 says. (It has
// no JOINTS_0 either, so its vertices' weights sum to 0: SPEC.md binds them to its own node so
// that at rest they stay at their bind positions.)
TEST(GltfScene, SkinnedMeshIgnoresItsNodeTransform) {
    TempDir dir;
    Json doc = scene_document(Json::array({{{"mesh", 0}, {"skin", 0}, {"translation", {7, 7, 7}}}, Json::object()}),
                              Json::array({{{"nodes", {0, 1}}}}));
    doc["skins"] = Json::array({{{"joints", {1}}}});
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    expect_point(result.soup.positions[1], {1, 0, 0});
    EXPECT_TRUE(result.soup.animation);
    EXPECT_FALSE(has_warning(result.soup, "skins ignored")) << all_warnings(result.soup);
}

TEST(GltfScene, DeepHierarchyNeedsNoDeepRecursion) {
    TempDir dir;
    // Deep enough that a recursive walk carrying a matrix per level would overflow 8 MiB.
    const int depth = 50000;
    Json nodes = Json::array();
    for (int i = 0; i < depth; ++i) {
        Json node = {{"translation", {1, 0, 0}}};
        if (i + 1 < depth) {
            node["children"] = {i + 1};
        } else {
            node["mesh"] = 0;
        }
        nodes.push_back(node);
    }
    const Imported result =
        import_document(dir, scene_document(nodes, Json::array({{{"nodes", {0}}}})));
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(x_of_first_position(result), float(depth));
}

struct BrokenGraph {
    const char* name;
    Json nodes;
    Json scenes;
    const char* message;
};

TEST(GltfScene, BrokenNodeGraphsAreCleanErrors) {
    const Json one_scene = Json::array({{{"nodes", {0}}}});
    const BrokenGraph cases[] = {
        {"self loop", Json::array({{{"mesh", 0}, {"children", {0}}}}), one_scene,
         "node 0 is its own ancestor (cycle)"},
        {"two-node cycle, as in assimp's RecursiveNodes",
         Json::array({{{"children", {1}}}, {{"children", {0}}}}), one_scene,
         "node 1 is its own ancestor (cycle)"},
        {"cycle outside the scene",
         Json::array({{{"mesh", 0}}, {{"children", {2}}}, {{"children", {1}}}}), one_scene,
         "node 2 is its own ancestor (cycle)"},
        {"cycle without scenes", Json::array({{{"children", {1}}}, {{"children", {0}}}}), nullptr,
         "node 1 is its own ancestor (cycle)"},
        {"child out of range", Json::array({{{"children", {5}}}}), one_scene,
         "node 0: child 5 out of range (1 node)"},
        {"negative child", Json::array({{{"children", {-1}}}}), one_scene,
         "node 0: child -1 out of range (1 node)"},
        {"mesh out of range", Json::array({{{"mesh", 3}}}), one_scene,
         "node 0: mesh 3 out of range (1 mesh)"},
        {"two parents", Json::array({{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}}),
         Json::array({{{"nodes", {0, 1}}}}), "node 2 has two parents (nodes 0 and 1)"},
        {"child listed twice", Json::array({{{"children", {1, 1}}}, {{"mesh", 0}}}), one_scene,
         "node 0 lists child 1 twice"},
        {"scene root is a child", Json::array({{{"children", {1}}}, {{"mesh", 0}}}),
         Json::array({{{"nodes", {0, 1}}}}),
         "scene 0 lists node 1 as a root, but it is a child of node 0"},
        {"scene lists a node twice", Json::array({{{"mesh", 0}}}),
         Json::array({{{"nodes", {0, 0}}}}), "scene 0 lists node 0 twice"},
        {"scene node out of range", Json::array({{{"mesh", 0}}}), Json::array({{{"nodes", {4}}}}),
         "scene 0: node 4 out of range (1 node)"},
        {"matrix of 15 numbers", Json::array({{{"mesh", 0}, {"matrix", std::vector<int>(15, 1)}}}),
         one_scene, "node 0: matrix has 15 numbers, 16 expected"},
        {"rotation of 3 numbers", Json::array({{{"mesh", 0}, {"rotation", {0, 0, 1}}}}), one_scene,
         "node 0: rotation has 3 numbers, 4 expected"},
    };
    TempDir dir;
    for (const BrokenGraph& c : cases) {
        SCOPED_TRACE(c.name);
        const Imported result = import_document(dir, scene_document(c.nodes, c.scenes));
        EXPECT_EQ(result.error.kind, ImportError::invalid);
        EXPECT_EQ(result.error.message, c.message);
        EXPECT_EQ(result.soup.polygon_count(), 0u);
        EXPECT_TRUE(result.soup.warnings.empty()) << "a failed import leaves the soup as it was";
    }
}

TEST(GltfScene, EmptyScenesGiveAnEmptySoupAndSaySo) {
    TempDir dir;
    Imported result =
        import_document(dir, scene_document(Json::array(), Json::array({Json::object()})));
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 0u);
    EXPECT_TRUE(has_warning(result.soup, "scene 0 shows no meshes")) << all_warnings(result.soup);
}

}  // namespace
}  // namespace gltf_test
