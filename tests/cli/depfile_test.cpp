// inkbake --depfile: the files a bake read, as a Makefile rule a build system reads back. The rule
// is parsed here by a reader written from Make's escaping rules, not by inkbake's writer.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cli_support.h"
#include "test_meshes_obj.h"

namespace {

using cli_test::inkbake;
using inkfin_test::fresh_dir;
using inkfin_test::read_file;
using inkfin_test::write_file;
using inkfin_test::kCubeObj;

// One rule `target: prerequisite...` back into words: an unescaped space separates, "\ " and
// "\#" are a space and a '#', "$$" is a '$'.
std::vector<std::string> make_words(const std::string& rule) {
    std::vector<std::string> words(1);
    for (size_t i = 0; i < rule.size(); ++i) {
        const char c = rule[i];
        if (c == '\\' && i + 1 < rule.size() && (rule[i + 1] == ' ' || rule[i + 1] == '#')) {
            words.back() += rule[++i];
        } else if (c == '$' && i + 1 < rule.size() && rule[i + 1] == '$') {
            words.back() += '$';
            ++i;
        } else if (c == ' ' || c == '\n') {
            if (!words.back().empty()) words.emplace_back();
        } else {
            words.back() += c;
        }
    }
    if (words.back().empty()) words.pop_back();
    return words;
}

// A tetrahedron whose indices and positions live in `bin_name` beside the .gltf.
void write_external_gltf(const std::string& dir, const std::string& gltf_name, const std::string& bin_name,
                         const std::string& bin_uri) {
    const uint16_t indices[12] = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    const float points[12] = {1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
    std::string bin(sizeof indices + sizeof points, '\0');
    std::memcpy(bin.data(), indices, sizeof indices);
    std::memcpy(bin.data() + sizeof indices, points, sizeof points);
    write_file(dir + "/" + bin_name, bin);
    write_file(dir + "/" + gltf_name,
               R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
               R"("meshes":[{"primitives":[{"attributes":{"POSITION":1},"indices":0}]}],)"
               R"("buffers":[{"uri":")" + bin_uri + R"(","byteLength":72}],)"
               R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":24},{"buffer":0,"byteOffset":24,"byteLength":48}],)"
               R"("accessors":[{"bufferView":0,"componentType":5123,"count":12,"type":"SCALAR"},)"
               R"({"bufferView":1,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,-1],"max":[1,1,1]}]})");
}

TEST(InkbakeDepfile, NamesTheGltfAndItsBufferEscapedForMake) {
    // A space in the folder, a '$' and a '#' in names: each must come back as the same path.
    const std::string dir = fresh_dir("depfile") + "/my models";
    ASSERT_EQ(std::system(("mkdir -p '" + dir + "'").c_str()), 0);
    write_external_gltf(dir, "tet #1.gltf", "tet $data.bin", "tet%20%24data.bin");
    const std::string output = dir + "/out $1.emesh", depfile = dir + "/out $1.emesh.d";
    const auto r = inkbake({dir + "/tet #1.gltf", "-o", output, "--depfile", depfile});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> words = make_words(read_file(depfile));
    ASSERT_EQ(words.size(), 3u) << read_file(depfile);
    EXPECT_EQ(words[0], output + ":");
    EXPECT_EQ(words[1], dir + "/tet #1.gltf");
    EXPECT_EQ(words[2], dir + "/tet $data.bin");
}

TEST(InkbakeDepfile, AnObjHasOnlyItself) {
    const std::string dir = fresh_dir("depfile_obj");
    write_file(dir + "/cube.obj", kCubeObj);
    const auto r = inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh", "--depfile", dir + "/cube.d"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_file(dir + "/cube.d"), dir + "/cube.emesh: " + dir + "/cube.obj\n");
}

// A depfile that would replace something the bake reads or writes, is not a .d, or is standard
// output is refused before the bake, and nothing is written.
TEST(InkbakeDepfile, RefusesToReplaceAnInputOrTheOutput) {
    const std::string dir = fresh_dir("depfile_refused");
    write_file(dir + "/cube.obj", kCubeObj);
    struct Case {
        std::string depfile;
        int exit_code;
    };
    for (const Case& c : {Case{dir + "/cube.obj", 1}, Case{dir + "/cube.emesh", 1}, Case{dir + "/cube.txt", 1},
                          Case{"-", 1}, Case{dir + "/no/such/folder/cube.d", 2}}) {
        SCOPED_TRACE(c.depfile);
        const auto r = inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh", "--depfile", c.depfile});
        EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
        EXPECT_EQ(r.err.rfind("inkbake: error: " + c.depfile + ": ", 0), 0u) << r.err;
        EXPECT_EQ(read_file(dir + "/cube.obj"), kCubeObj);
        EXPECT_FALSE(inkfin_test::file_exists(dir + "/cube.emesh")) << "baked although the depfile was refused";
    }
}

}  // namespace
