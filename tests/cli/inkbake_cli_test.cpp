// inkbake's command-line contract: exit codes, one-line errors naming the file, atomic output.
#include <gtest/gtest.h>

#include "cli_support.h"
#include "test_meshes_obj.h"

using cli_test::inkbake;
using inkfin_test::fresh_dir;
using inkfin_test::kCubeObj;
using inkfin_test::read_file;
using inkfin_test::write_file;

TEST(InkbakeCli, BakesAQuadCubeWithTheContractCounts) {
    const std::string dir = fresh_dir("cube");
    write_file(dir + "/cube.obj", kCubeObj);
    auto r = inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    nlohmann::json info = cli_test::info_json(dir + "/cube.emesh");
    EXPECT_EQ(info["version"], "1.2");  // its hard edges split the corners: render vertices
    EXPECT_EQ(info["vertices"], 8);
    EXPECT_EQ(info["render_vertices"], 24);
    EXPECT_EQ(info["triangles"], 12);
    EXPECT_EQ(info["edges"], 18);
    EXPECT_EQ(info["boundary_edges"], 0);
    EXPECT_EQ(info["nonmanifold_edges"], 0);
    EXPECT_EQ(info["bbox_min"], nlohmann::json({-1.0, -1.0, -1.0}));
    EXPECT_EQ(info["bbox_max"], nlohmann::json({1.0, 1.0, 1.0}));
    ASSERT_EQ(info["sections"].size(), 8u);  // VERT TRIS EDGE EVOS META, RVTX RMAP RTRI
    for (const auto& s : info["sections"]) {
        EXPECT_EQ(s["offset"].get<uint64_t>() % 4096, 0u);
        EXPECT_EQ(s["size"].get<uint64_t>(), s["count"].get<uint64_t>() * s["stride"].get<uint64_t>());
    }
    EXPECT_EQ(info["metadata"]["source"], "cube.obj");
    EXPECT_EQ(cli_test::emesh({"validate", dir + "/cube.emesh"}).exit_code, 0);
}

TEST(InkbakeCli, NoArgumentsIsAUsageError) {
    auto r = inkbake({});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("inkbake: error: ", 0), 0u) << r.err;
}

TEST(InkbakeCli, HelpListsGroupsAndDefaults) {
    auto r = inkbake({"--help"});
    EXPECT_EQ(r.exit_code, 0);
    for (const char* s : {"Basics", "Geometry", "--weld", "--up", "--crease-angle", "default: 40", "--quiet"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(InkbakeCli, MissingInputIsAnIoErrorAndWritesNothing) {
    const std::string dir = fresh_dir("missing");
    auto r = inkbake({dir + "/nope.obj", "-o", dir + "/out.emesh"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "inkbake: error: " + dir + "/nope.obj: cannot open: No such file or directory\n");
    EXPECT_TRUE(inkfin_test::list_dir(dir).empty());
}

TEST(InkbakeCli, InvalidInputLeavesAnExistingOutputUntouched) {
    const std::string dir = fresh_dir("untouched");
    write_file(dir + "/bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    write_file(dir + "/out.emesh", "precious old contents");
    auto r = inkbake({dir + "/bad.obj", "-o", dir + "/out.emesh"});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_EQ(cli_test::count_lines_with(r.err, "error:"), 1) << r.err;
    EXPECT_NE(r.err.find(dir + "/bad.obj: "), std::string::npos) << r.err;
    EXPECT_EQ(read_file(dir + "/out.emesh"), "precious old contents");
    EXPECT_EQ(inkfin_test::list_dir(dir), (std::vector<std::string>{"bad.obj", "out.emesh"}));
}

TEST(InkbakeCli, FileWithoutTrianglesIsInvalid) {
    const std::string dir = fresh_dir("points");
    write_file(dir + "/points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n");
    auto r = inkbake({dir + "/points.obj", "-o", dir + "/out.emesh"});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_NE(r.err.find("no triangles"), std::string::npos) << r.err;
    EXPECT_FALSE(inkfin_test::file_exists(dir + "/out.emesh"));
}

TEST(InkbakeCli, UnwritableOutputIsAnIoError) {
    const std::string dir = fresh_dir("unwritable");
    write_file(dir + "/cube.obj", kCubeObj);
    auto r = inkbake({dir + "/cube.obj", "-o", dir + "/no/such/dir/out.emesh"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err.rfind("inkbake: error: " + dir + "/no/such/dir/out.emesh: ", 0), 0u) << r.err;
}

TEST(InkbakeCli, WarningsGoToStderrUnlessQuiet) {
    const std::string dir = fresh_dir("warn");
    // The second face repeats a vertex: dropped with a warning.
    write_file(dir + "/w.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 1 2\n");
    auto r = inkbake({dir + "/w.obj", "-o", dir + "/w.emesh"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "inkbake: warning: " + dir + "/w.obj: dropped 1 degenerate triangle (a vertex repeated after welding)\n");
    r = inkbake({dir + "/w.obj", "-o", dir + "/w.emesh", "--quiet"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");
}

TEST(InkbakeCli, VerbosePrintsStatistics) {
    const std::string dir = fresh_dir("verbose");
    write_file(dir + "/cube.obj", kCubeObj);
    auto r = inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh", "-v"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("triangles   12"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("edges       18: 0 boundary, 0 non-manifold, 12 crease, 6 diagonal"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("creases     12 above the angle, 12 of them on long runs, 12 hard normal edges"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("render      24 vertices: 8 welded vertices have more than one normal"), std::string::npos) << r.out;
    // Above the cube's 90 degrees nothing is a crease: one smooth surface, no render vertices.
    r = inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh", "-v", "--crease-angle", "95"});
    EXPECT_NE(r.out.find("render      none: every vertex has one normal"), std::string::npos) << r.out;
}

TEST(InkbakeCli, UpZTurnsTheModel) {
    const std::string dir = fresh_dir("upz");
    write_file(dir + "/tall.obj", "v 0 0 0\nv 1 0 0\nv 0 0 5\nf 1 2 3\n");
    ASSERT_EQ(inkbake({dir + "/tall.obj", "-o", dir + "/t.emesh", "--up", "z"}).exit_code, 0);
    nlohmann::json info = cli_test::info_json(dir + "/t.emesh");
    EXPECT_EQ(info["bbox_max"][1], 5.0);
    EXPECT_EQ(info["bbox_max"][2], 0.0);
    EXPECT_EQ(inkbake({dir + "/tall.obj", "-o", dir + "/t.emesh", "--up", "x"}).exit_code, 1);
}

TEST(InkbakeCli, SameInputBakesToIdenticalBytes) {
    const std::string dir = fresh_dir("determinism");
    write_file(dir + "/cube.obj", kCubeObj);
    ASSERT_EQ(inkbake({dir + "/cube.obj", "-o", dir + "/a.emesh"}).exit_code, 0);
    ASSERT_EQ(inkbake({dir + "/cube.obj", "-o", dir + "/b.emesh"}).exit_code, 0);
    EXPECT_EQ(read_file(dir + "/a.emesh"), read_file(dir + "/b.emesh"));
}

// The bake splits work across cores (normals beside edges, the edges in halves, the file and its
// generated EVOs in 4 MiB pieces on several threads), and glibc's huge-page tunable is set by a
// re-exec: none of it may change a byte of the output. 100,000 triangles make 150,000 edges (two
// halves) and an 18 MB file (eight pieces). The edge grouping's and the OBJ parser's splits need
// bigger meshes and have their own tests (topology_test, obj_chunks_test).
TEST(InkbakeCli, ThreadsAndHugePagesDoNotChangeTheBytes) {
    const std::string dir = fresh_dir("threads");
    inkfin_test::write_torus_obj(dir + "/torus.obj");
    const std::string bake = inkfin_test::program("inkbake");
    auto one = inkfin_test::run_command({"/usr/bin/env", "INKFIN_THREADS=1", "INKFIN_NO_HUGE_PAGES=1", bake,
                                         dir + "/torus.obj", "-o", dir + "/one.emesh"});
    auto two = inkfin_test::run_command({"/usr/bin/env", "INKFIN_THREADS=2", bake, dir + "/torus.obj", "-o",
                                         dir + "/two.emesh"});
    auto many = inkfin_test::run_command({"/usr/bin/env", "INKFIN_THREADS=7", bake, dir + "/torus.obj", "-o",
                                          dir + "/many.emesh"});
    ASSERT_EQ(one.exit_code, 0) << one.err;
    ASSERT_EQ(two.exit_code, 0) << two.err;
    ASSERT_EQ(many.exit_code, 0) << many.err;
    const std::string reference = read_file(dir + "/one.emesh");
    EXPECT_GT(reference.size(), size_t(16) << 20);
    EXPECT_TRUE(reference == read_file(dir + "/two.emesh"));
    EXPECT_TRUE(reference == read_file(dir + "/many.emesh"));
}
