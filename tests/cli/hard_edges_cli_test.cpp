// Hard surfaces keep their hard edges: inkbake writes render vertices (format 1.2) where the
// normals split, CREASE on those edges and on long runs above the angle, and nothing new for a
// smooth mesh; checked through the programs against answers built into the inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "cli_support.h"

using cli_test::emesh;
using cli_test::inkbake;
using inkfin_test::fresh_dir;
using inkfin_test::read_file;
using inkfin_test::write_file;

namespace {

// The cube of side 2 with a `vn` per face, every corner naming its face's normal.
const char* const kCubeWithNormalsObj =
    "v -1 -1 -1\nv 1 -1 -1\nv -1 1 -1\nv 1 1 -1\nv -1 -1 1\nv 1 -1 1\nv -1 1 1\nv 1 1 1\n"
    "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0\n"
    "f 1//1 3//1 4//1 2//1\nf 5//2 6//2 8//2 7//2\nf 1//3 2//3 6//3 5//3\n"
    "f 3//4 7//4 8//4 4//4\nf 1//5 5//5 7//5 3//5\nf 2//6 4//6 8//6 6//6\n";

// A closed cylinder of radius 1, y from -1 to 1, `n` side quads with radial normals per position
// and flat caps of triangles with +-Y normals (as an exporter writes a hard-edged cap).
std::string cylinder_obj(int n, bool normals) {
    std::string obj;
    char line[128];
    for (int ring = 0; ring < 2; ++ring)
        for (int i = 0; i < n; ++i) {
            const double a = 2 * M_PI * i / n;
            snprintf(line, sizeof line, "v %.9g %d %.9g\n", std::cos(a), ring ? 1 : -1, std::sin(a));
            obj += line;
        }
    obj += "v 0 -1 0\nv 0 1 0\n";
    for (int i = 0; i < n && normals; ++i) {
        const double a = 2 * M_PI * i / n;
        snprintf(line, sizeof line, "vn %.9g 0 %.9g\n", std::cos(a), std::sin(a));
        obj += line;
    }
    if (normals) obj += "vn 0 -1 0\nvn 0 1 0\n";
    auto corner = [&](int v, int vn) { return " " + std::to_string(v + 1) + (normals ? "//" + std::to_string(vn + 1) : ""); };
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        obj += "f" + corner(i, i) + corner(n + i, i) + corner(n + j, j) + corner(j, j) + "\n";
        obj += "f" + corner(2 * n, n) + corner(i, n) + corner(j, n) + "\n";
        obj += "f" + corner(2 * n + 1, n + 1) + corner(n + j, n + 1) + corner(n + i, n + 1) + "\n";
    }
    return obj;
}

nlohmann::json dump(const std::string& path, const char* what) {
    auto r = emesh({"dump", path, what, "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
}

size_t crease_edges(const std::string& path) {
    size_t n = 0;
    const nlohmann::json edges = dump(path, "edges");
    for (const auto& e : edges["edges"]) n += (e["flags"].get<uint32_t>() & 4u) != 0;
    return n;
}

}  // namespace

TEST(HardEdgesCli, CubeWithCornerNormalsGetsEachFaceItsOwnNormal) {
    const std::string dir = fresh_dir("hard_cube");
    write_file(dir + "/cube.obj", kCubeWithNormalsObj);
    ASSERT_EQ(inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh"}).exit_code, 0);
    ASSERT_EQ(emesh({"validate", dir + "/cube.emesh"}).exit_code, 0);
    const nlohmann::json info = cli_test::info_json(dir + "/cube.emesh");
    EXPECT_EQ(info["version"], "1.2");
    EXPECT_EQ(info["vertices"], 8);
    EXPECT_EQ(info["render_vertices"], 24);
    EXPECT_EQ(info["metadata"]["options"]["crease_min_run"], 0.2);
    // Each corner (+-1, +-1, +-1) has three render vertices, one per axis, pointing its way.
    const nlohmann::json r = dump(dir + "/cube.emesh", "render_vertices");
    std::map<size_t, std::set<int>> axes;
    for (size_t i = 0; i < r["normals"].size(); ++i) {
        int axis = -1;
        for (int a = 0; a < 3; ++a) {
            const double n = r["normals"][i][a].get<double>();
            if (n == 0) continue;
            EXPECT_EQ(axis, -1) << r["normals"][i];
            axis = a;
            EXPECT_EQ(n, r["positions"][i][a].get<double>()) << i;  // +-1, the position's sign
        }
        axes[r["vertices"][i].get<size_t>()].insert(axis);
    }
    ASSERT_EQ(axes.size(), 8u);
    for (const auto& [v, a] : axes) EXPECT_EQ(a, (std::set<int>{0, 1, 2})) << v;
    EXPECT_EQ(crease_edges(dir + "/cube.emesh"), 12u);
}

TEST(HardEdgesCli, CylinderKeepsSmoothSidesAndFlatCapsWithOrWithoutNormals) {
    const int n = 24;
    const std::string dir = fresh_dir("hard_cylinder");
    for (const bool normals : {true, false}) {
        write_file(dir + "/c.obj", cylinder_obj(n, normals));
        ASSERT_EQ(inkbake({dir + "/c.obj", "-o", dir + "/c.emesh"}).exit_code, 0);
        ASSERT_EQ(emesh({"validate", dir + "/c.emesh"}).exit_code, 0);
        const nlohmann::json info = cli_test::info_json(dir + "/c.emesh");
        EXPECT_EQ(info["vertices"], 2 * n + 2);
        EXPECT_EQ(info["render_vertices"], 4 * n + 2) << normals;  // rim: a side and a cap one each
        EXPECT_EQ(crease_edges(dir + "/c.emesh"), size_t(2 * n)) << normals;  // the rims
        const nlohmann::json r = dump(dir + "/c.emesh", "render_vertices");
        size_t radial = 0, flat = 0;
        for (size_t i = 0; i < r["normals"].size(); ++i) {
            const auto& p = r["positions"][i];
            const auto& v = r["normals"][i];
            const double px = p[0].get<double>(), pz = p[2].get<double>(), l = std::hypot(px, pz);
            if (std::fabs(v[1].get<double>()) > 0.999) {
                ++flat;
                EXPECT_EQ(v[1].get<double>() > 0, p[1].get<double>() > 0) << i;
            } else {
                ++radial;
                EXPECT_NEAR(v[0].get<double>(), px / l, 1e-6) << i;
                EXPECT_NEAR(v[1].get<double>(), 0, 1e-6) << i;
                EXPECT_NEAR(v[2].get<double>(), pz / l, 1e-6) << i;
            }
        }
        EXPECT_EQ(radial, size_t(2 * n)) << normals;
        EXPECT_EQ(flat, size_t(2 * n + 2)) << normals;
    }
}

TEST(HardEdgesCli, RenderVerticesAreTheSameBytesWhateverTheThreads) {
    const std::string dir = fresh_dir("hard_threads");
    write_file(dir + "/c.obj", cylinder_obj(6000, false));  // 12,002 split vertices: shared out
    const std::string bake = inkfin_test::program("inkbake");
    auto one = inkfin_test::run_command({"/usr/bin/env", "INKFIN_THREADS=1", bake, dir + "/c.obj", "-o", dir + "/a.emesh"});
    auto all = inkfin_test::run_command({bake, dir + "/c.obj", "-o", dir + "/b.emesh"});
    ASSERT_EQ(one.exit_code, 0) << one.err;
    ASSERT_EQ(all.exit_code, 0) << all.err;
    EXPECT_EQ(cli_test::info_json(dir + "/a.emesh")["render_vertices"], 4 * 6000 + 2);
    EXPECT_EQ(read_file(dir + "/a.emesh"), read_file(dir + "/b.emesh"));
}

TEST(HardEdgesCli, SmoothMeshFileHasNoRenderVerticesAndTheAngleRule) {
    // A smooth (crease-free) bake is the file the bake wrote before render vertices: 1.0, no
    // crease_min_run in META, and --crease-min-run changes no byte of it.
    const std::string dir = fresh_dir("hard_smooth");
    write_file(dir + "/c.obj", cylinder_obj(24, false));
    ASSERT_EQ(inkbake({dir + "/c.obj", "-o", dir + "/a.emesh", "--crease-angle", "100"}).exit_code, 0);
    ASSERT_EQ(inkbake({dir + "/c.obj", "-o", dir + "/b.emesh", "--crease-angle", "100", "--crease-min-run", "3"}).exit_code, 0);
    const nlohmann::json info = cli_test::info_json(dir + "/a.emesh");
    EXPECT_EQ(info["version"], "1.0");
    EXPECT_EQ(info["render_vertices"], info["vertices"]);
    EXPECT_FALSE(info["metadata"]["options"].contains("crease_min_run"));
    EXPECT_EQ(read_file(dir + "/a.emesh"), read_file(dir + "/b.emesh"));
}

TEST(HardEdgesCli, ScansStaySmoothAndHardSurfacesSplit) {
    const struct {
        const char* file;
        bool split;
    } cases[] = {{"stanford-bunny.obj", false}, {"bun_zipper.ply", false}, {"homer.obj", false},
                 {"cube_no_bottom.obj", true}, {"sword-quad-dominant.obj", true}};
    for (const auto& c : cases) {
        const std::string input = cli_test::testdata(std::string("real/") + c.file);
        if (input.empty()) GTEST_SKIP() << "../shared/testdata is not here";
        const std::string out = fresh_dir("hard_real") + "/m.emesh";
        ASSERT_EQ(inkbake({input, "-o", out, "--quiet"}).exit_code, 0) << c.file;
        const nlohmann::json info = cli_test::info_json(out);
        EXPECT_EQ(info["version"], c.split ? "1.2" : "1.0") << c.file;
        EXPECT_EQ(info["render_vertices"] > info["vertices"], c.split) << c.file;
    }
}

// inkbake --simplify (issue 13): a 1.3 file with SNRM, its scales in META, per render vertex
// on a hard-edged cube; the scale list's errors are one line and write nothing.
TEST(HardEdgesCli, SimplifyBakesSmoothedNormalsAtTheScalesAsked) {
    const std::string dir = fresh_dir("simplify_cli");
    write_file(dir + "/cube.obj", kCubeWithNormalsObj);
    ASSERT_EQ(inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh", "--simplify"}).exit_code, 0);
    ASSERT_EQ(emesh({"validate", dir + "/cube.emesh"}).exit_code, 0);
    nlohmann::json info = cli_test::info_json(dir + "/cube.emesh");
    EXPECT_EQ(info["version"], "1.3");
    EXPECT_EQ(info["smoothed_levels"], 3);
    EXPECT_EQ(info["metadata"]["options"]["simplify_scales"], nlohmann::json::parse("[0.02,0.05,0.12]"));
    bool found = false;
    for (const auto& s : info["sections"])
        if (s["tag"] == "SNRM") {
            found = true;
            EXPECT_EQ(s["count"], 3 * 24) << "three levels of the 24 render vertices";
        }
    EXPECT_TRUE(found);

    // The hard cube's faces are flat: every level of every render vertex is its own normal.
    const nlohmann::json smoothed = dump(dir + "/cube.emesh", "smoothed_normals");
    const nlohmann::json drawn = dump(dir + "/cube.emesh", "render_vertices");
    ASSERT_EQ(smoothed["levels"].size(), 3u);
    for (const auto& level : smoothed["levels"]) {
        ASSERT_EQ(level.size(), 24u);
        for (size_t v = 0; v < 24; ++v)
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(level[v][c].get<double>(), drawn["normals"][v][c].get<double>(), 1e-4) << v;
    }

    ASSERT_EQ(inkbake({dir + "/cube.obj", "-o", dir + "/one.emesh", "--simplify-scales", "0.1"}).exit_code, 0);
    EXPECT_EQ(cli_test::info_json(dir + "/one.emesh")["smoothed_levels"], 1);

    for (const char* bad : {"", "0.05,0.02", "0,1", "1,2,3,4,5,6,7,8,9"}) {
        const auto r = inkbake({dir + "/cube.obj", "-o", dir + "/bad.emesh", "--simplify-scales", bad});
        EXPECT_EQ(r.exit_code, 1) << bad;
        EXPECT_EQ(r.err.rfind(std::string("inkbake: error: --simplify-scales ") + bad + ": ", 0), 0u) << r.err;
        EXPECT_EQ(cli_test::count_lines_with(r.err, "error"), 1) << r.err;
        EXPECT_FALSE(inkfin_test::file_exists(dir + "/bad.emesh")) << bad;
    }
    // Without --simplify nothing changes: the cube stays the 1.2 file it was.
    ASSERT_EQ(inkbake({dir + "/cube.obj", "-o", dir + "/plain.emesh"}).exit_code, 0);
    info = cli_test::info_json(dir + "/plain.emesh");
    EXPECT_EQ(info["version"], "1.2");
    EXPECT_EQ(info["smoothed_levels"], 0);
    const auto none = emesh({"dump", dir + "/plain.emesh", "smoothed_normals", "--json"});
    EXPECT_EQ(none.exit_code, 3);
    EXPECT_NE(none.err.find("the file has no SNRM section (bake with --simplify)"), std::string::npos) << none.err;
}
