// gltf_buffers_test.cpp — external buffer files: found next to the .gltf only, URL-decoded,
// regular files of the declared size only; and broken embedded data: URIs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "gltf_test_support.h"

namespace gltf_test {
namespace {

Json external_triangle(const std::string& uri, std::string& bin) {
    Json doc = {{"asset", {{"version", "2.0"}}}, {"nodes", Json::array({{{"mesh", 0}}})}};
    BufferBuilder buffer(doc);
    const int position = buffer.add_vec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
    doc["meshes"] =
        Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", position}}}}})}}});
    buffer.finish_external(uri);
    bin = buffer.bytes();
    return doc;
}

TEST(GltfExternalBuffers, FoundRelativeToTheGltfWithUrlDecoding) {
    TempDir dir;
    std::string bin;
    ASSERT_EQ(::mkdir(dir.path("models").c_str(), 0700), 0);
    ASSERT_EQ(::mkdir(dir.path("buffers").c_str(), 0700), 0);
    const Json doc = external_triangle("../buffers/my%20buffer.bin", bin);
    dir.write("buffers/my buffer.bin", bin);
    const Imported result = import_bytes(dir, doc.dump(), "models/t.gltf");
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 1u);
}

TEST(GltfExternalBuffers, NotLookedForInTheCurrentDirectory) {
    TempDir dir;
    std::string bin;
    ASSERT_EQ(::mkdir(dir.path("sub").c_str(), 0700), 0);
    dir.write("sub/t.gltf", external_triangle("t.bin", bin).dump());
    dir.write("t.bin", bin);  // beside the current directory, not beside the .gltf
    char previous[4096];
    ASSERT_NE(::getcwd(previous, sizeof previous), nullptr);
    ASSERT_EQ(::chdir(dir.path("").c_str()), 0);
    const Imported result = import_path("sub/t.gltf");
    ASSERT_EQ(::chdir(previous), 0);
    EXPECT_EQ(result.error.kind, ImportError::io);
    EXPECT_EQ(result.error.message, "cannot read buffer 't.bin': No such file or directory");
}

TEST(GltfExternalBuffers, OnlyRegularFilesOfTheRightSize) {
    TempDir dir;
    std::string bin;
    ASSERT_EQ(::mkdir(dir.path("folder.bin").c_str(), 0700), 0);
    Imported result = import_bytes(dir, external_triangle("folder.bin", bin).dump(), "dir.gltf");
    EXPECT_EQ(result.error.kind, ImportError::io);
    EXPECT_EQ(result.error.message, "cannot read buffer 'folder.bin': not a regular file");

    // A device that never ends is refused instead of read until memory runs out.
    const std::string zero = "../../../../../../../../../../../dev/zero";
    result = import_bytes(dir, external_triangle(zero, bin).dump(), "zero.gltf");
    EXPECT_EQ(result.error.kind, ImportError::io);
    EXPECT_EQ(result.error.message, "cannot read buffer '" + zero + "': not a regular file");

    dir.write("short.bin", bin.substr(0, 20));
    result = import_bytes(dir, external_triangle("short.bin", bin).dump(), "short.gltf");
    EXPECT_EQ(result.error.kind, ImportError::invalid);
    EXPECT_NE(result.error.message.find("File size mismatch"), std::string::npos)
        << result.error.message;
}

TEST(GltfExternalBuffers, BrokenDataUriIsAnError) {
    TempDir dir;
    Json doc = one_triangle_document();
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAA";
    const Imported result = import_document(dir, doc);
    EXPECT_EQ(result.error.kind, ImportError::invalid);
    EXPECT_NE(result.error.message.find("Failed to decode 'uri'"), std::string::npos)
        << result.error.message;
}

}  // namespace
}  // namespace gltf_test
