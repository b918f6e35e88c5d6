// `emesh info` on metadata of any JSON shape: a "source" that is a number, a boolean, null, an
// array or an object, and META that is no JSON at all, are printed without a crash (the JSON
// library's type_error used to abort the program), and `emesh validate` names the wrong type.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "test_meshes_obj.h"

using cli_test::emesh;
using inkfin_test::fresh_dir;
using inkfin_test::read_file;
using inkfin_test::write_file;

namespace {

// The baked cube with its META's `"source":"cube.obj"` replaced by `replacement`, padded with
// spaces to the same length, so no offset moves (the hashes then differ: `info` does not check
// them, `validate` reports them).
std::string cube_with_source(const std::string& dir, const std::string& replacement) {
    write_file(dir + "/cube.obj", inkfin_test::kCubeObj);
    EXPECT_EQ(cli_test::inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh"}).exit_code, 0);
    std::string bytes = read_file(dir + "/cube.emesh");
    const std::string original = "\"source\":\"cube.obj\"";
    const size_t at = bytes.find(original);
    EXPECT_NE(at, std::string::npos);
    EXPECT_LE(replacement.size(), original.size());
    std::string padded = replacement;
    padded.resize(original.size(), ' ');
    bytes.replace(at, original.size(), padded);
    write_file(dir + "/cube.emesh", bytes);
    return dir + "/cube.emesh";
}

uint64_t u64_at(const std::string& b, size_t at) {
    uint64_t v;
    std::memcpy(&v, b.data() + at, 8);
    return v;
}
uint32_t u32_at(const std::string& b, size_t at) {
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}
void put_u64(std::string& b, size_t at, uint64_t v) { std::memcpy(&b[at], &v, 8); }

// The baked cube with its META, the last section inkbake writes (for a file without render
// vertices: the cube baked smooth), replaced by `meta` of any length: the entry's size and count
// and the file size follow (SPEC.md's offsets), the hashes do not (`info` and `dump` do not
// check them).
std::string cube_with_meta(const std::string& dir, const std::string& meta) {
    write_file(dir + "/cube.obj", inkfin_test::kCubeObj);
    EXPECT_EQ(cli_test::inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh", "--crease-angle", "95"}).exit_code, 0);
    std::string bytes = read_file(dir + "/cube.emesh");
    const uint64_t table = u64_at(bytes, 24);
    const uint32_t count = u32_at(bytes, 32), entry_size = u32_at(bytes, 36);
    size_t entry = 0;
    for (uint32_t i = 0; i < count; ++i)
        if (bytes.compare(table + uint64_t(i) * entry_size, 4, "META") == 0) entry = table + uint64_t(i) * entry_size;
    EXPECT_NE(entry, 0u);
    const uint64_t offset = u64_at(bytes, entry + 8);
    EXPECT_EQ(bytes.size(), (offset + u64_at(bytes, entry + 16) + 4095) / 4096 * 4096) << "META is not the last section";
    bytes.resize(offset);
    bytes += meta;
    bytes.resize((bytes.size() + 4095) / 4096 * 4096, '\0');
    put_u64(bytes, entry + 16, meta.size());
    put_u64(bytes, entry + 24, meta.size());
    put_u64(bytes, 16, bytes.size());
    write_file(dir + "/cube.emesh", bytes);
    return dir + "/cube.emesh";
}

}  // namespace

TEST(EmeshMetadataCli, DeeplyNestedMetadataIsRefusedWithoutRunningOutOfStack) {
    const std::string path =
        cube_with_meta(fresh_dir("meta_deep"), "{\"a\":" + std::string(200000, '[') + std::string(200000, ']') + "}");
    for (const std::vector<std::string>& args : {std::vector<std::string>{"info", path}, {"info", path, "--json"},
                                                 {"dump", path, "metadata", "--json"}, {"validate", path}}) {
        const auto r = emesh(args);
        EXPECT_EQ(r.signal, 0) << args[0] << ": " << r.err;
        EXPECT_EQ(r.exit_code, args[0] == "info" ? 0 : 3) << args[0] << ": " << r.err;
    }
    EXPECT_NE(emesh({"dump", path, "metadata", "--json"}).err.find("nesting deeper than 64 levels"), std::string::npos);
    EXPECT_NE(emesh({"info", path}).out.find("metadata   not valid JSON: nesting deeper than 64 levels"), std::string::npos);
}

TEST(EmeshMetadataCli, InfoReadsASourceOfEveryJsonShape) {
    const struct {
        const char* source;
        const char* type;
    } shapes[] = {{"5", "number"}, {"true", "boolean"}, {"null", "null"}, {"[1,2]", "array"}, {"{\"a\":1}", "object"}};
    for (const auto& shape : shapes) {
        const std::string path = cube_with_source(fresh_dir("meta_shape"), std::string("\"source\":") + shape.source);
        auto r = emesh({"info", path});
        EXPECT_EQ(r.signal, 0) << shape.source << ": " << r.err;
        EXPECT_EQ(r.exit_code, 0) << shape.source << ": " << r.err;
        EXPECT_NE(r.out.find(std::string("  source     (a JSON ") + shape.type + ", not a file name)"), std::string::npos)
            << r.out;
        r = emesh({"info", path, "--json"});
        EXPECT_EQ(r.exit_code, 0) << shape.source << ": " << r.err;
        const nlohmann::json j = nlohmann::json::parse(r.out);
        EXPECT_EQ(j["metadata"]["source"], nlohmann::json::parse(shape.source)) << r.out;

        r = emesh({"validate", path, "--json"});
        EXPECT_EQ(r.exit_code, 3);
        bool named = false;
        const nlohmann::json report = nlohmann::json::parse(r.out);
        for (const auto& p : report["problems"])
            named = named || (p["code"] == 38 && p["name"] == "metadata_type" &&
                              p["message"].get<std::string>().find("\"source\"") != std::string::npos);
        EXPECT_TRUE(named) << r.out;
    }
}

TEST(EmeshMetadataCli, InfoSaysWhenMetadataIsNoJson) {
    const std::string path = cube_with_source(fresh_dir("meta_garbage"), "\"source\":}");
    auto r = emesh({"info", path});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("  metadata   not valid JSON: invalid value at byte "), std::string::npos) << r.out;
    r = emesh({"info", path, "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out)["metadata"].is_null());
    r = emesh({"validate", path});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_NE(r.err.find(": bad_metadata: META is not one valid JSON object: invalid value at byte "), std::string::npos)
        << r.err;
}
