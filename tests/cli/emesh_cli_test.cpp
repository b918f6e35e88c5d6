// emesh info / validate / dump as a user or a script runs them.
#include <gtest/gtest.h>

#include <algorithm>

#include "cli_support.h"
#include "test_meshes_obj.h"

using cli_test::emesh;
using inkfin_test::fresh_dir;
using inkfin_test::read_file;
using inkfin_test::write_file;

namespace {

std::string baked_cube(const std::string& dir) {
    write_file(dir + "/cube.obj", inkfin_test::kCubeObj);
    EXPECT_EQ(cli_test::inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh"}).exit_code, 0);
    return dir + "/cube.emesh";
}

// The cube baked as one smooth surface (no edge above the crease angle): a file without RVTX.
std::string baked_smooth_cube(const std::string& dir) {
    write_file(dir + "/cube.obj", inkfin_test::kCubeObj);
    EXPECT_EQ(cli_test::inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh", "--crease-angle", "95"}).exit_code, 0);
    return dir + "/cube.emesh";
}

}  // namespace

TEST(EmeshCli, ValidFileValidates) {
    const std::string path = baked_cube(fresh_dir("valid"));
    auto r = emesh({"validate", path});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, path + ": valid\n");
    r = emesh({"validate", path, "--json"});
    EXPECT_EQ(r.exit_code, 0);
    nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["valid"], true);
    EXPECT_TRUE(j["problems"].empty());
}

TEST(EmeshCli, CorruptPayloadFailsValidationNamingTheSection) {
    const std::string path = baked_cube(fresh_dir("corrupt"));
    std::string bytes = read_file(path);
    bytes[4096 + 3] ^= 0x40;  // inside the first section's payload (VERT)
    write_file(path, bytes);
    auto r = emesh({"validate", path});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_NE(r.err.find("emesh: error: " + path + ": hash_mismatch: section 0 (VERT)"), std::string::npos) << r.err;
    r = emesh({"validate", path, "--json"});
    EXPECT_EQ(r.exit_code, 3);
    nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["valid"], false);
    EXPECT_FALSE(j["problems"].empty());
}

TEST(EmeshCli, TruncatedFileIsOneCleanError) {
    const std::string path = baked_cube(fresh_dir("truncated"));
    std::string bytes = read_file(path);
    write_file(path, bytes.substr(0, 9000));
    for (const char* cmd : {"info", "validate"}) {
        auto r = emesh({cmd, path});
        EXPECT_EQ(r.exit_code, 3) << cmd;
        EXPECT_EQ(r.signal, 0);
        EXPECT_EQ(cli_test::count_lines_with(r.err, "emesh: error: " + path + ": truncated"), 1) << r.err;
    }
}

TEST(EmeshCli, NotAnEmeshFileSaysSo) {
    const std::string dir = fresh_dir("notemesh");
    write_file(dir + "/x.emesh", "solid cube\nendsolid\n");
    auto r = emesh({"info", dir + "/x.emesh"});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_EQ(r.err, "emesh: error: " + dir + "/x.emesh: bad_magic: not an .emesh file (magic bytes differ)\n");
}

TEST(EmeshCli, MissingFileIsAnIoError) {
    auto r = emesh({"info", "/nonexistent/x.emesh"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "emesh: error: /nonexistent/x.emesh: cannot open: No such file or directory\n");
}

TEST(EmeshCli, HumanInfoNamesCountsAndSections) {
    const std::string path = baked_cube(fresh_dir("human"));
    auto r = emesh({"info", path});
    EXPECT_EQ(r.exit_code, 0);
    for (const char* s : {"vertices   8", "triangles  12", "edges      18", "VERT", "TRIS", "EDGE", "EVOS", "META"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(EmeshCli, DumpGivesSectionContents) {
    const std::string path = baked_cube(fresh_dir("dump"));
    auto r = emesh({"dump", path, "vertices", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json v = nlohmann::json::parse(r.out);
    EXPECT_EQ(v["positions"].size(), 8u);
    EXPECT_EQ(v["positions"][0], nlohmann::json({-1.0, -1.0, -1.0}));
    r = emesh({"dump", path, "edges", "--json"});
    nlohmann::json e = nlohmann::json::parse(r.out);
    EXPECT_EQ(e["edges"].size(), 18u);
    EXPECT_EQ(e["edges"][0]["face_count"], 2);
    EXPECT_EQ(emesh({"dump", path, "nonsense", "--json"}).exit_code, 1);
}

// The vertices a runtime draws: a 1.2 file's render vertices (the split cube in the fuzz seeds,
// written by the format tests: 8 welded corners, 24 render vertices), otherwise the welded ones.
TEST(EmeshCli, InfoReportsRenderVertices) {
    const std::string split = std::string(INKFIN_TESTS_DIR) + "/fuzz/seeds/emesh/split_cube.emesh";
    nlohmann::json j = cli_test::info_json(split);
    EXPECT_EQ(j["version"], "1.2");
    EXPECT_EQ(j["vertices"], 8);
    EXPECT_EQ(j["render_vertices"], 24);
    auto r = emesh({"info", split});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("  vertices   8\n  render     24 vertices (RVTX: split where normals differ)\n"), std::string::npos) << r.out;

    const std::string baked = baked_smooth_cube(fresh_dir("render_info"));
    j = cli_test::info_json(baked);
    EXPECT_EQ(j["vertices"], 8);
    EXPECT_EQ(j["render_vertices"], 8);
    r = emesh({"info", baked});
    EXPECT_NE(r.out.find("  render     8 vertices (the welded ones: no RVTX)\n"), std::string::npos) << r.out;
}

TEST(EmeshCli, DumpRenderVerticesGivesEachWithItsWeldedVertex) {
    const std::string split = std::string(INKFIN_TESTS_DIR) + "/fuzz/seeds/emesh/split_cube.emesh";
    auto r = emesh({"dump", split, "render_vertices", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json d = nlohmann::json::parse(r.out);
    ASSERT_EQ(d["positions"].size(), 24u);
    ASSERT_EQ(d["normals"].size(), 24u);
    ASSERT_EQ(d["vertices"].size(), 24u);
    const nlohmann::json welded = nlohmann::json::parse(emesh({"dump", split, "vertices", "--json"}).out);
    for (size_t i = 0; i < 24; ++i) {
        const size_t v = d["vertices"][i].get<size_t>();
        EXPECT_EQ(v, i / 3) << i;  // three per corner, in corner order
        EXPECT_EQ(d["positions"][i], welded["positions"][v]) << i;
        // Each a face's normal: one axis, unit length.
        int nonzero = 0;
        for (const auto& c : d["normals"][i]) nonzero += c.get<double>() != 0.0;
        EXPECT_EQ(nonzero, 1) << d["normals"][i];
    }
    // Without RVTX: the welded vertices, each its own.
    const std::string baked = baked_smooth_cube(fresh_dir("render_dump"));
    d = nlohmann::json::parse(emesh({"dump", baked, "render_vertices", "--json"}).out);
    const nlohmann::json plain = nlohmann::json::parse(emesh({"dump", baked, "vertices", "--json"}).out);
    EXPECT_EQ(d["positions"], plain["positions"]);
    EXPECT_EQ(d["normals"], plain["normals"]);
    EXPECT_EQ(d["vertices"], nlohmann::json({0, 1, 2, 3, 4, 5, 6, 7}));
}

// export writes the mesh back as an OBJ that bakes to the same mesh: same counts, same positions
// bit for bit (shortest exact float text), same triangles.
TEST(EmeshCli, ExportedObjBakesBackToTheSameMesh) {
    const std::string dir = fresh_dir("export");
    inkfin_test::write_torus_obj(dir + "/torus.obj", 24, 16);
    ASSERT_EQ(cli_test::inkbake({dir + "/torus.obj", "-o", dir + "/torus.emesh"}).exit_code, 0);
    auto r = emesh({"export", dir + "/torus.emesh", dir + "/again.obj"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    ASSERT_EQ(cli_test::inkbake({dir + "/again.obj", "-o", dir + "/again.emesh"}).exit_code, 0);
    for (const char* kind : {"vertices", "triangles", "edges"}) {
        auto first = emesh({"dump", dir + "/torus.emesh", kind, "--json"});
        auto second = emesh({"dump", dir + "/again.emesh", kind, "--json"});
        ASSERT_EQ(first.exit_code, 0);
        EXPECT_EQ(first.out, second.out) << kind;
    }
}

TEST(EmeshCli, ExportIntoAMissingFolderFailsAndWritesNothing) {
    const std::string dir = fresh_dir("export_bad");
    const std::string path = baked_cube(dir);
    const std::string output = dir + "/no/such/folder/cube.obj";
    auto r = emesh({"export", path, output});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(cli_test::count_lines_with(r.err, "emesh: error: " + output + ": cannot create a temporary file"), 1) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(EmeshCli, ExportKeepsAnExistingOutputWhenTheInputIsBad) {
    const std::string dir = fresh_dir("export_keep");
    const std::string path = baked_cube(dir);
    write_file(path, read_file(path).substr(0, 5000));
    write_file(dir + "/out.obj", "keep");
    auto r = emesh({"export", path, dir + "/out.obj"});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_EQ(read_file(dir + "/out.obj"), "keep");
}
