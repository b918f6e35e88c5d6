// gltf_bad_files_test.cpp — the malformed and edge-case files in ../shared/testdata/bad,
// collected from other importers' test suites, and real GLBs cut at every length or randomly
// corrupted. Each gives a clean error or a clean soup, and which one is asserted; none may crash
// (run this under the sanitizers too).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gltf_test_support.h"

namespace gltf_test {
namespace {

struct BadFile {
    const char* file;
    ImportError::Kind kind;  // none: a clean soup is expected
    const char* text;        // the error message, or a warning the soup must carry ("" none)
    size_t triangles;
};

TEST(GltfBadFiles, EachGivesTheExpectedErrorOrSoup) {
    const BadFile cases[] = {
        {"bad/assimp-glTF2/RecursiveNodes/RecursiveNodes.gltf", ImportError::invalid,
         "node 1 is its own ancestor (cycle)", 0},
        {"bad/assimp-glTF2/IndexOutOfRange/IndexOutOfRange.gltf", ImportError::invalid,
         "mesh 0 primitive 0: index 255 out of range (24 positions), element 0 of indices accessor "
         "0",
         0},
        {"bad/assimp-glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", ImportError::invalid,
         "mesh 0 primitive 0: index 65535 out of range (24 positions), element 0 of indices "
         "accessor 0",
         0},
        {"bad/assimp-glTF2/MissingBin/BoxTextured.gltf", ImportError::io,
         "cannot read buffer 'BoxTextured0.bin': No such file or directory", 0},
        // tinygltf's own checks, passed on as it words them.
        {"bad/tinygltf/invalid-buffer-view-index.gltf", ImportError::invalid,
         "accessor[0] invalid bufferView", 0},
        {"bad/tinygltf/invalid-primitive-indices.gltf", ImportError::invalid,
         "primitive indices accessor out of bounds", 0},
        {"bad/tinygltf/integer-out-of-bounds.gltf", ImportError::invalid,
         "'byteLength' property is not a positive integer.", 0},
        // "scene": 0 without any scenes: the root nodes are used, and there are none.
        {"bad/assimp-glTF2/TestNoRootNode/NoScene.gltf", ImportError::none,
         "scene 0 does not exist (the file has no scenes): using every root node", 0},
        {"bad/assimp-glTF2/TestNoRootNode/SceneWithoutNodes.gltf", ImportError::none,
         "scene 0 shows no meshes", 0},
        // Its one broken reference is an image's, and images are never read.
        {"bad/tinygltf/invalid-buffer-index.gltf", ImportError::none,
         "the file has no scenes, and its root nodes show no meshes", 0},
        {"bad/tinygltf/zero-sized-bin-chunk-issue-440.glb", ImportError::none, "", 1},
        // Two triangle meshes cut short (35 vertices, 35 indices) keep their whole triangles.
        {"bad/assimp-glTF2/IncorrectVertexArrays/Cube.gltf", ImportError::none,
         "skipped 4 primitives of mode LINES", 12 + 11 + 12 + 11},
        {"bad/draco/ZeroLengthBufferView.gltf", ImportError::none, "", 2},
        {"bad/assimp-glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb", ImportError::none, "", 12},
        {"bad/assimp-glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", ImportError::none,
         "", 12},
    };
    for (const BadFile& c : cases) {
        if (!file_exists(testdata(c.file))) continue;
        SCOPED_TRACE(c.file);
        const Imported result = import_path(testdata(c.file));
        EXPECT_EQ(result.error.kind, c.kind) << result.error.message;
        if (c.kind != ImportError::none) {
            EXPECT_EQ(result.error.message, c.text);
            EXPECT_TRUE(is_empty(result.soup));
            continue;
        }
        expect_consistent(result.soup);
        EXPECT_EQ(result.soup.polygon_count(), c.triangles);
        if (*c.text) {
            EXPECT_TRUE(has_warning(result.soup, c.text)) << all_warnings(result.soup);
        }
    }
}

TEST(GltfBadFiles, IncorrectVertexArraysWarnsAboutTheCutTriangles) {
    SKIP_WITHOUT_TESTDATA("bad/assimp-glTF2/IncorrectVertexArrays/Cube.gltf");
    const Imported cube = import_path(testdata("bad/assimp-glTF2/IncorrectVertexArrays/Cube.gltf"));
    ASSERT_FALSE(cube.error) << cube.error.message;
    EXPECT_TRUE(has_warning(cube.soup,
                            "mesh 1 primitive 0: 35 vertices are not a whole number of "
                            "triangles; the last 2 ignored"))
        << all_warnings(cube.soup);
    EXPECT_TRUE(has_warning(cube.soup,
                            "mesh 5 primitive 0: 35 indices are not a whole number of "
                            "triangles; the last 2 ignored"))
        << all_warnings(cube.soup);
}

TEST(GltfBadFiles, InfinitePositionsAreKeptAsRead) {
    SKIP_WITHOUT_TESTDATA("bad/assimp-glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb");
    const Imported box =
        import_path(testdata("bad/assimp-glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb"));
    ASSERT_FALSE(box.error) << box.error.message;
    // Every x is +-inf in the file; the root node swaps y and z, which must not smear the
    // infinity into NaN in the other coordinates.
    ASSERT_EQ(box.soup.positions.size(), 24u);
    for (const Vec3f& p : box.soup.positions) {
        EXPECT_TRUE(std::isinf(p.x));
        EXPECT_EQ(std::fabs(p.y), 0.5f);
        EXPECT_EQ(std::fabs(p.z), 0.5f);
    }
}

TEST(GltfBadFiles, GlbCutAtEveryLengthIsAnError) {
    for (const char* file : {"gltf/Box.glb", "gltf/Box_Draco.glb",
                             "bad/tinygltf/zero-sized-bin-chunk-issue-440.glb"}) {
        if (!file_exists(testdata(file))) continue;
        SCOPED_TRACE(file);
        const std::string glb = read_file(testdata(file));
        TempDir dir;
        for (size_t length = 0; length < glb.size(); ++length) {
            const Imported result = import_bytes(dir, glb.substr(0, length), "cut.glb");
            ASSERT_TRUE(result.error) << "accepted a GLB cut at " << length << " bytes";
        }
    }
}

// Cut, with the header's length made to match: the container is consistent, so the error has
// to come from the chunks, the JSON, tinygltf, Draco or the accessor checks.
TEST(GltfBadFiles, GlbCutWithMatchingHeaderLengthNeverCrashes) {
    for (const char* file : {"gltf/Box.glb", "gltf/Box_Draco.glb"}) {
        if (!file_exists(testdata(file))) continue;
        SCOPED_TRACE(file);
        const std::string glb = read_file(testdata(file));
        TempDir dir;
        for (size_t length = 12; length < glb.size(); ++length) {
            std::string cut = glb.substr(0, length);
            for (int i = 0; i < 4; ++i) cut[size_t(8 + i)] = char((length >> (8 * i)) & 0xFF);
            const Imported result = import_bytes(dir, cut, "cut.glb");
            EXPECT_TRUE(result.error || result.soup.polygon_count() <= 12) << length;
        }
    }
}

TEST(GltfBadFiles, RandomCorruptionGivesAnErrorOrAConsistentSoup) {
    std::mt19937 random(20240613);  // fixed: a failure must be reproducible
    for (const char* file : {"gltf/Box.glb", "gltf/Box_Draco.glb",
                             "gltf/BoxTextured-glTF-Embedded/BoxTextured.gltf"}) {
        if (!file_exists(testdata(file))) continue;
        SCOPED_TRACE(file);
        const std::string original = read_file(testdata(file));
        const bool binary = original.compare(0, 4, "glTF") == 0;
        TempDir dir;
        for (int round = 0; round < 400; ++round) {
            std::string bytes = original;
            const int changes = 1 + int(random() % 4);
            for (int c = 0; c < changes; ++c) {
                bytes[random() % bytes.size()] = char(random() % 256);
            }
            SCOPED_TRACE("round " + std::to_string(round));
            import_bytes(dir, bytes, binary ? "broken.glb" : "broken.gltf");
        }
    }
}

TEST(GltfBadFiles, FailedImportLeavesTheSoupAsItWas) {
    SKIP_WITHOUT_TESTDATA("bad/assimp-glTF2/IndexOutOfRange/IndexOutOfRange.gltf");
    PolygonSoup soup;
    ASSERT_FALSE(inkbake::import_gltf(testdata("gltf/Box.glb"), soup));
    const PolygonSoup before = soup;
    const ImportError error = inkbake::import_gltf(
        testdata("bad/assimp-glTF2/IndexOutOfRange/IndexOutOfRange.gltf"), soup);
    ASSERT_TRUE(error);
    EXPECT_EQ(soup.positions.size(), before.positions.size());
    EXPECT_EQ(soup.normals.size(), before.normals.size());
    EXPECT_EQ(soup.face_offsets, before.face_offsets);
    EXPECT_EQ(soup.corner_position, before.corner_position);
    EXPECT_EQ(soup.corner_normal, before.corner_normal);
    EXPECT_EQ(soup.warnings, before.warnings);
}

}  // namespace
}  // namespace gltf_test
