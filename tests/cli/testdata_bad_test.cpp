// Every file of ../shared/testdata/bad: a clean bake whose output validates, or a clean error
// (exit 2 or 3, one "error:" line naming the file) and no output file. None crashes.
#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <functional>
#include <map>

#include "cli_support.h"

namespace {

bool is_mesh_input(const std::string& name) {
    for (const char* ext : {".obj", ".ply", ".off", ".stl", ".gltf", ".glb"})
        if (name.size() > strlen(ext) && name.compare(name.size() - strlen(ext), strlen(ext), ext) == 0) return true;
    return name == "payload_JVN42386607";  // a malformed PLY without an extension
}

void walk(const std::string& dir, std::vector<std::string>& files) {
    for (const std::string& name : inkfin_test::list_dir(dir)) {
        const std::string path = dir + "/" + name;
        struct stat st;
        if (stat(path.c_str(), &st) != 0) continue;
        if (S_ISDIR(st.st_mode)) walk(path, files);
        else if (is_mesh_input(name)) files.push_back(path);
    }
}

// Outcomes pinned for files whose right answer is clear: the exit code inkbake must give.
const std::map<std::string, int> kExpectedExit = {
    {"assimp/point_cloud.obj", 3},             // points only: no triangles
    {"assimp/testline.obj", 3},                // lines only
    {"assimp/testpoints.obj", 3},
    {"assimp/testmixed.obj", 0},               // quads kept, lines and points skipped
    {"assimp/box_UTF16BE.obj", 0},             // UTF-16 text is read
    {"assimp/concave_polygon.obj", 0},         // one 64-gon, triangulated
    {"draco/cube_quads.obj", 0},
    {"draco/cube_quads.ply", 0},
    {"draco/test_lines.obj", 3},
    {"draco/inf_nan.obj", 3},                  // its only triangle uses a NaN vertex
    {"tinyobjloader/cornell_box.obj", 0},      // negative indices
    {"assimp-glTF2/IndexOutOfRange/IndexOutOfRange.gltf", 3},
    {"assimp-glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", 3},
    {"assimp-glTF2/MissingBin/BoxTextured.gltf", 2},  // its .bin is not there
    {"assimp-glTF2/RecursiveNodes/RecursiveNodes.gltf", 3},
    {"assimp-glTF2/TestNoRootNode/NoScene.gltf", 3},
    {"glTF-Asset-Generator/Mesh_PrimitiveMode_00.gltf", 3},  // points
    {"glTF-Asset-Generator/Mesh_PrimitiveMode_04.gltf", 0},  // triangle strip
    {"glTF-Asset-Generator/Mesh_PrimitiveMode_05.gltf", 0},  // triangle fan
};

}  // namespace

TEST(BadTestdata, EveryFileBakesCleanlyOrFailsCleanly) {
    const std::string root = cli_test::testdata("bad");
    if (root.empty()) GTEST_SKIP() << "../shared/testdata is not here";
    std::vector<std::string> files;
    walk(root, files);
    ASSERT_GT(files.size(), 50u);
    int baked = 0, refused = 0;
    for (const std::string& input : files) {
        SCOPED_TRACE(input);
        const std::string dir = inkfin_test::fresh_dir("bad");
        const std::string out = dir + "/out.emesh";
        auto r = cli_test::inkbake({input, "-o", out});
        ASSERT_EQ(r.signal, 0) << "inkbake crashed";
        const std::string relative = input.substr(root.size() + 1);
        if (auto it = kExpectedExit.find(relative); it != kExpectedExit.end()) {
            EXPECT_EQ(r.exit_code, it->second) << r.err;
        }
        if (r.exit_code == 0) {
            ++baked;
            EXPECT_EQ(cli_test::count_lines_with(r.err, "error:"), 0) << r.err;
            auto v = cli_test::emesh({"validate", out});
            EXPECT_EQ(v.exit_code, 0) << v.err;
        } else {
            ++refused;
            EXPECT_TRUE(r.exit_code == 2 || r.exit_code == 3) << "exit " << r.exit_code << ": " << r.err;
            EXPECT_EQ(cli_test::count_lines_with(r.err, "error:"), 1) << r.err;
            EXPECT_EQ(r.err.find("inkbake: error: " + input + ": "), r.err.find("inkbake: error: ")) << r.err;
            EXPECT_NE(r.err.find("inkbake: error: " + input + ": "), std::string::npos) << r.err;
            EXPECT_FALSE(inkfin_test::file_exists(out)) << "output written on failure";
            EXPECT_TRUE(inkfin_test::list_dir(dir).empty()) << "temporary left behind";
        }
    }
    // Tell the reader what happened overall.
    printf("bad testdata: %zu files, %d baked, %d refused cleanly\n", files.size(), baked, refused);
}
