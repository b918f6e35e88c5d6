// gltf_container_test.cpp — the file as a whole: what is not glTF at all, JSON problems,
// required extensions, broken sections the bake ignores, and GLB containers written here with
// every chunk problem.
#include <gtest/gtest.h>

#include <cstring>

#include "gltf_test_support.h"

namespace gltf_test {
namespace {

TEST(GltfBadInput, MissingOrUnreadableInputFileIsAnIoError) {
    TempDir dir;
    Imported result = import_path(dir.path("nothing.gltf"));
    EXPECT_EQ(result.error.kind, ImportError::io);
    EXPECT_EQ(result.error.message, "cannot open: No such file or directory");
    result = import_path(dir.path(""));
    EXPECT_EQ(result.error.kind, ImportError::io);
}

TEST(GltfBadInput, NotGltfAtAll) {
    TempDir dir;
    const struct {
        const char* bytes;
        const char* message;
    } cases[] = {
        {"", "the file is empty"},
        {"[1, 2]", "the JSON is not an object: not a glTF file"},
        {"{}", "no \"asset\" object: not a glTF 2.0 file"},
        {"{\"asset\": {}}", "no asset.version: not a glTF 2.0 file"},
        {"{\"asset\": {\"version\": \"1.0\"}}", "glTF version \"1.0\" is not supported (2.0 only)"},
        // The rest of this message is nlohmann/json's wording.
        {"solid cube\nfacet normal 0 0 1\n", "invalid JSON: parse error at line 1, column 1: "},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.bytes);
        const Imported result = import_bytes(dir, c.bytes, "x.gltf");
        EXPECT_EQ(result.error.kind, ImportError::invalid);
        EXPECT_EQ(result.error.message.substr(0, std::strlen(c.message)), c.message);
    }
}

TEST(GltfBadInput, JsonNestedTooDeeplyIsRefusedBeforeAnyRecursiveParser) {
    TempDir dir;
    Json doc = one_triangle_document();
    std::string text = doc.dump();
    const std::string bomb = std::string(100000, '[') + std::string(100000, ']');
    text.insert(text.size() - 1, ",\"extras\":" + bomb);
    const Imported result = import_bytes(dir, text, "deep.gltf");
    EXPECT_EQ(result.error.kind, ImportError::invalid);
    EXPECT_NE(result.error.message.find("JSON nests deeper than 256 levels"), std::string::npos)
        << result.error.message;
    // Brackets inside strings do not count.
    doc["extras"] = std::string(1000, '[');
    EXPECT_FALSE(import_document(dir, doc).error);
}

TEST(GltfBadInput, RequiredExtensions) {
    TempDir dir;
    Json doc = one_triangle_document();
    doc["extensionsRequired"] = {"KHR_materials_unlit", "KHR_texture_transform",
                                 "KHR_mesh_quantization"};
    EXPECT_FALSE(import_document(dir, doc).error);
    doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    const Imported result = import_document(dir, doc);
    EXPECT_EQ(result.error.kind, ImportError::invalid);
    EXPECT_EQ(result.error.message,
              "the file requires extension EXT_meshopt_compression, which inkbake cannot read");
}

// --- GLB containers -----------------------------------------------------------------------

std::string one_triangle_glb(std::string* json_out = nullptr, std::string* bin_out = nullptr) {
    Json doc = {{"asset", {{"version", "2.0"}}}, {"nodes", Json::array({{{"mesh", 0}}})}};
    BufferBuilder buffer(doc);
    const int position = buffer.add_vec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
    doc["meshes"] =
        Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", position}}}}})}}});
    buffer.finish_for_glb();
    if (json_out) *json_out = doc.dump();
    if (bin_out) *bin_out = buffer.bytes();
    return make_glb(doc.dump(), buffer.bytes());
}

void set_u32(std::string& bytes, size_t at, uint32_t value) {
    for (int i = 0; i < 4; ++i) bytes[at + size_t(i)] = char((value >> (8 * i)) & 0xFF);
}

TEST(GltfGlb, WellFormedGlbWrittenHere) {
    TempDir dir;
    const Imported result = import_bytes(dir, one_triangle_glb(), "t.glb");
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 1u);
    // The container is told by its magic, not by the file name.
    EXPECT_FALSE(import_bytes(dir, one_triangle_glb(), "t.gltf").error);
}

TEST(GltfGlb, BrokenContainers) {
    TempDir dir;
    std::string json;
    const std::string glb = one_triangle_glb(&json);
    const size_t bin_chunk = 20 + (json.size() + 3) / 4 * 4;

    std::string version_one = glb;
    set_u32(version_one, 4, 1);
    Imported result = import_bytes(dir, version_one, "v1.glb");
    EXPECT_EQ(result.error.message, "GLB version 1 is not supported (glTF 2.0 only)");

    std::string long_header = glb;
    set_u32(long_header, 8, uint32_t(glb.size() + 4));
    result = import_bytes(dir, long_header, "long.glb");
    EXPECT_EQ(result.error.message, "GLB truncated: its header says " +
                                        std::to_string(glb.size() + 4) + " bytes, the file has " +
                                        std::to_string(glb.size()));

    // tinygltf 2.7 would read 8 bytes past the data for this one.
    std::string long_bin = glb;
    set_u32(long_bin, bin_chunk, uint32_t(glb.size() - bin_chunk));
    result = import_bytes(dir, long_bin, "longbin.glb");
    EXPECT_EQ(result.error.message, "GLB BIN chunk at byte " + std::to_string(bin_chunk) +
                                        " says " + std::to_string(glb.size() - bin_chunk) +
                                        " bytes, only " +
                                        std::to_string(glb.size() - bin_chunk - 8) + " remain");

    std::string bin_first = glb;
    bin_first.replace(16, 4, std::string("BIN\0", 4));
    result = import_bytes(dir, bin_first, "binfirst.glb");
    EXPECT_EQ(result.error.message, "GLB's first chunk is BIN, not JSON");

    const std::string empty_bin = make_glb(json, "");
    result = import_bytes(dir, empty_bin, "nobin.glb");
    EXPECT_EQ(result.error.kind, ImportError::invalid);
    EXPECT_EQ(result.error.message,
              "Invalid binary data in `Buffer', or GLB with empty BIN chunk.");
}

TEST(GltfGlb, TrailingBytesAndUnknownChunks) {
    TempDir dir;
    std::string json;
    const std::string glb = one_triangle_glb(&json);
    Imported result = import_bytes(dir, glb + std::string(8, 'x'), "trailing.glb");
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_TRUE(has_warning(result.soup, "8 bytes after the end of the GLB ignored"))
        << all_warnings(result.soup);

    // A chunk of an unknown type after BIN is skipped, as the specification asks.
    std::string extra = glb;
    std::string chunk;
    chunk += std::string("\x04\0\0\0", 4) + "XTRA" + "abcd";
    extra += chunk;
    set_u32(extra, 8, uint32_t(extra.size()));
    result = import_bytes(dir, extra, "extra.glb");
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 1u);
}

TEST(GltfGlb, JsonChunkPaddedWithZeroBytes) {
    TempDir dir;
    std::string json, bin;
    one_triangle_glb(&json, &bin);
    while (json.size() % 4 != 3) json += ' ';
    json += '\0';  // a zero byte where the specification wants a space
    const Imported result = import_bytes(dir, make_glb(json, bin), "zeros.glb");
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 1u);
}

TEST(GltfBadInput, Utf8ByteOrderMarkIsSkipped) {
    TempDir dir;
    const Imported result =
        import_bytes(dir, "\xEF\xBB\xBF" + one_triangle_document().dump(), "bom.gltf");
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 1u);
}

TEST(GltfBadInput, ErrorsTinygltfRecoversFromBecomeWarnings) {
    TempDir dir;
    Json doc = one_triangle_document();
    // tinygltf drops a primitive without attributes, says so in its error text, and loads the rest.
    doc["meshes"][0]["primitives"].insert(doc["meshes"][0]["primitives"].begin(), Json::object());
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 1u);
    EXPECT_TRUE(has_warning(result.soup, "attributes")) << all_warnings(result.soup);
}

TEST(GltfBadInput, BrokenSectionsTheBakeIgnoresCannotFailTheLoad) {
    TempDir dir;
    Json doc = one_triangle_document();
    // Each of these alone makes tinygltf 2.7 refuse the whole file.
    doc["images"] = Json::array({{{"uri", "missing.png"}},
                                 {{"uri", "data:image/png;base64,!!"}},
                                 {{"bufferView", 99}},
                                 Json::object()});
    doc["textures"] = Json::array({{{"source", 0}}});
    doc["skins"] = Json::array({Json::object()});
    doc["cameras"] = Json::array({Json::object()});
    doc["extensions"] = {{"KHR_lights_punctual", {{"lights", Json::array({{{"type", 5}}})}}}};
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 1u);
    EXPECT_TRUE(
        has_warning(result.soup, "textures, cameras, lights ignored: only geometry is baked"))
        << all_warnings(result.soup);
    // Skins are kept since format 1.4; a malformed one is dropped by name instead.
    EXPECT_TRUE(has_warning(result.soup, "skins dropped: skin 0 has no list of joints")) << all_warnings(result.soup);
}

TEST(GltfBadInput, AMalformedAnimationIsDroppedNotTheFile) {
    TempDir dir;
    Json doc = one_triangle_document();
    doc["animations"] = Json::array({{{"channels", Json::array({{{"sampler", 0}}})}, {"samplers", Json::array()}}});
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.polygon_count(), 1u);
    EXPECT_TRUE(has_warning(result.soup, "animation 0 dropped: its channels or samplers lack required fields"))
        << all_warnings(result.soup);
}

TEST(GltfBadInput, GpuInstancingIsReportedAsIgnored) {
    TempDir dir;
    Json doc = one_triangle_document();
    doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_TRUE(has_warning(result.soup, "EXT_mesh_gpu_instancing ignored"))
        << all_warnings(result.soup);
    doc["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
    EXPECT_TRUE(import_document(dir, doc).error);
}

}  // namespace
}  // namespace gltf_test
