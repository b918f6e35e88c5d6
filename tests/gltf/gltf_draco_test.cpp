// gltf_draco_test.cpp — KHR_draco_mesh_compression primitives whose stream or mapping is
// broken: Box_Draco.glb taken apart, edited and put back together.
#include <gtest/gtest.h>

#include <algorithm>

#include "gltf_test_support.h"

namespace gltf_test {
namespace {

// Box_Draco.glb's JSON and BIN chunk, to be edited and put back together.
bool split_box_draco(Json& doc, std::string& bin) {
    if (!file_exists(testdata("gltf/Box_Draco.glb"))) return false;
    const std::string glb = read_file(testdata("gltf/Box_Draco.glb"));
    auto u32 = [&](size_t at) {
        uint32_t v = 0;
        for (int i = 3; i >= 0; --i) v = v << 8 | uint8_t(glb[at + size_t(i)]);
        return v;
    };
    const uint32_t json_size = u32(12);
    doc = Json::parse(glb.substr(20, json_size));
    bin = glb.substr(20 + json_size + 8, u32(20 + json_size));
    return true;
}

TEST(GltfDraco, BrokenStreamsAndMappings) {
    Json doc;
    std::string bin;
    if (!split_box_draco(doc, bin)) GTEST_SKIP() << "Box_Draco.glb not found";
    TempDir dir;
    Json& draco = doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"];

    Imported result =
        import_bytes(dir, make_glb(doc.dump(), std::string(bin.size(), '\0')), "zero.glb");
    EXPECT_EQ(result.error.kind, ImportError::invalid);
    EXPECT_EQ(
        result.error.message.find("mesh 0 primitive 0: KHR_draco_mesh_compression: Draco cannot "
                                  "decode bufferView 0: "),
        0u)
        << result.error.message;

    Json no_position = doc;
    no_position["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]
               ["attributes"]
                   .erase("POSITION");
    result = import_bytes(dir, make_glb(no_position.dump(), bin), "noposition.glb");
    EXPECT_EQ(result.error.message,
              "mesh 0 primitive 0: KHR_draco_mesh_compression maps no POSITION attribute");

    draco["attributes"]["POSITION"] = 9;
    result = import_bytes(dir, make_glb(doc.dump(), bin), "id.glb");
    EXPECT_EQ(result.error.message,
              "mesh 0 primitive 0: Draco attribute 9 (POSITION) is not in the Draco stream");

    draco["attributes"]["POSITION"] = 1;
    draco["bufferView"] = 4;
    result = import_bytes(dir, make_glb(doc.dump(), bin), "view.glb");
    EXPECT_EQ(
        result.error.message,
        "mesh 0 primitive 0: KHR_draco_mesh_compression: bufferView 4 out of range (1 bufferView)");

    draco["bufferView"] = "0";
    result = import_bytes(dir, make_glb(doc.dump(), bin), "string.glb");
    EXPECT_EQ(result.error.message,
              "mesh 0 primitive 0: KHR_draco_mesh_compression has no integer bufferView");
}

TEST(GltfDraco, EveryTruncationOfTheStreamIsCleanlyHandled) {
    Json doc;
    std::string bin;
    if (!split_box_draco(doc, bin)) GTEST_SKIP() << "Box_Draco.glb not found";
    TempDir dir;
    for (size_t length = 0; length < bin.size(); ++length) {
        Json cut = doc;
        cut["bufferViews"][0]["byteLength"] = length;
        cut["buffers"][0]["byteLength"] = std::max<size_t>(length, 1);
        const Imported result = import_bytes(
            dir, make_glb(cut.dump(), bin.substr(0, std::max<size_t>(length, 1))), "cut.glb");
        EXPECT_TRUE(result.error || result.soup.polygon_count() <= 12) << length;
    }
}

}  // namespace
}  // namespace gltf_test
