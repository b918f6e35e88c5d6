// inkbake --subdivide / --field / --marks and `emesh dump field|marks` as users run them: the
// dump contract's names, the file's new sections, reproducible bytes, and real meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "cli_support.h"
#include "test_meshes_obj.h"

using cli_test::emesh;
using cli_test::inkbake;
using inkfin_test::fresh_dir;
using inkfin_test::kCubeObj;
using inkfin_test::read_file;
using inkfin_test::write_file;

namespace {

nlohmann::json dump(const std::string& file, const std::string& kind) {
    auto r = emesh({"dump", file, kind, "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out, nullptr, false);
}

double dot3(const nlohmann::json& a, const nlohmann::json& b) {
    return a[0].get<double>() * b[0].get<double>() + a[1].get<double>() * b[1].get<double>() +
           a[2].get<double>() * b[2].get<double>();
}

// Every field direction unit, tangent to its vertex normal, and finite; positions are the vertices.
void expect_field_contract(const std::string& file) {
    const nlohmann::json field = dump(file, "field"), vertices = dump(file, "vertices");
    ASSERT_TRUE(field.is_object());
    const size_t n = vertices["positions"].size();
    ASSERT_EQ(field["positions"].size(), n);
    ASSERT_EQ(field["directions"].size(), n);
    ASSERT_EQ(field["k1"].size(), n);
    ASSERT_EQ(field["k2"].size(), n);
    size_t bad = 0;
    for (size_t i = 0; i < n; ++i) {
        const auto& d = field["directions"][i];
        // nlohmann writes NaN as null, which get<double>() refuses: check the type first.
        if (!d[0].is_number() || !field["k1"][i].is_number() || !field["k2"][i].is_number()) {
            ++bad;
            continue;
        }
        bad += !(std::fabs(std::sqrt(dot3(d, d)) - 1) < 1e-5) || !(std::fabs(dot3(d, vertices["normals"][i])) < 1e-5) ||
               field["positions"][i] != vertices["positions"][i];
    }
    EXPECT_EQ(bad, 0u) << file;
}

}  // namespace

TEST(SurfaceCli, SubdividedCubeWithFieldAndMarksDumpsTheContract) {
    const std::string dir = fresh_dir("surface");
    write_file(dir + "/cube.obj", kCubeObj);
    auto r = inkbake({dir + "/cube.obj", "-o", dir + "/a.emesh", "--subdivide", "2", "--field", "--marks", "100"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(emesh({"validate", dir + "/a.emesh"}).exit_code, 0);
    nlohmann::json info = cli_test::info_json(dir + "/a.emesh");
    EXPECT_EQ(info["version"], "1.2");  // the 1.1 sections are in it, and the flat faces' render vertices
    EXPECT_EQ(info["vertices"], 98);
    EXPECT_EQ(info["triangles"], 192);
    std::map<std::string, nlohmann::json> sections;
    for (const auto& s : info["sections"]) sections[s["tag"]] = s;
    ASSERT_TRUE(sections.count("FELD"));
    ASSERT_TRUE(sections.count("SEED"));
    EXPECT_EQ(sections["FELD"]["count"], 98);
    EXPECT_EQ(sections["FELD"]["stride"], 32);
    EXPECT_EQ(sections["FELD"]["known"], true);
    EXPECT_EQ(sections["SEED"]["count"], 100);
    EXPECT_EQ(sections["SEED"]["stride"], 24);
    EXPECT_EQ(info["metadata"]["options"]["subdivide"], 2);
    EXPECT_EQ(info["metadata"]["options"]["scheme"], "catmark");
    expect_field_contract(dir + "/a.emesh");

    const nlohmann::json marks = dump(dir + "/a.emesh", "marks");
    ASSERT_EQ(marks["positions"].size(), 100u);
    ASSERT_EQ(marks["ids"].size(), 100u);
    std::vector<bool> seen(100, false);
    for (size_t i = 0; i < 100; ++i) {
        const auto& p = marks["positions"][i];
        // On the sharp-edged cube every seed lies on a face: one coordinate has magnitude 1.
        const double m = std::fmax(std::fabs(p[0].get<double>()), std::fmax(std::fabs(p[1].get<double>()), std::fabs(p[2].get<double>())));
        EXPECT_NEAR(m, 1.0, 1e-5);
        const int id = marks["ids"][i];
        ASSERT_TRUE(id >= 0 && id < 100);
        EXPECT_FALSE(seen[size_t(id)]);
        seen[size_t(id)] = true;
    }
}

TEST(SurfaceCli, BakesWithFieldAndMarksAreByteIdentical) {
    const std::string dir = fresh_dir("repeat");
    write_file(dir + "/cube.obj", kCubeObj);
    for (const char* out : {"/a.emesh", "/b.emesh"}) {
        auto r = inkbake({dir + "/cube.obj", "-o", dir + out, "--subdivide", "3", "--crease-angle", "180", "--field",
                          "--marks", "300"});
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    EXPECT_EQ(read_file(dir + "/a.emesh"), read_file(dir + "/b.emesh"));
}

TEST(SurfaceCli, PlainBakeStaysVersion10WithoutNewSections) {
    const std::string dir = fresh_dir("plain");
    write_file(dir + "/cube.obj", kCubeObj);
    // Smooth (no edge above 95 degrees), so no render vertices either.
    ASSERT_EQ(inkbake({dir + "/cube.obj", "-o", dir + "/c.emesh", "--crease-angle", "95"}).exit_code, 0);
    EXPECT_EQ(cli_test::info_json(dir + "/c.emesh")["version"], "1.0");
    auto r = emesh({"dump", dir + "/c.emesh", "field", "--json"});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_NE(r.err.find("no FELD section"), std::string::npos) << r.err;
    r = emesh({"dump", dir + "/c.emesh", "marks", "--json"});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_NE(r.err.find("no SEED section"), std::string::npos) << r.err;
}

TEST(SurfaceCli, OptionRangesAreUsageErrors) {
    const std::string dir = fresh_dir("ranges");
    write_file(dir + "/cube.obj", kCubeObj);
    for (const std::vector<std::string>& extra :
         {std::vector<std::string>{"--subdivide", "9"}, {"--scheme", "butterfly"}, {"--field-symmetry", "3"},
          {"--marks", "1000001"}}) {
        std::vector<std::string> args = {dir + "/cube.obj", "-o", dir + "/x.emesh"};
        args.insert(args.end(), extra.begin(), extra.end());
        auto r = inkbake(args);
        EXPECT_EQ(r.exit_code, 1) << extra[0] << " " << extra[1];
        EXPECT_FALSE(inkfin_test::file_exists(dir + "/x.emesh"));
    }
}

TEST(SurfaceCli, TooManySubdivisionLevelsIsRefusedWithTheCount) {
    const std::string input = cli_test::testdata("real/bunny.ply");
    if (input.empty()) GTEST_SKIP() << "../shared/testdata is not here";
    const std::string out = fresh_dir("limit") + "/x.emesh";
    auto r = inkbake({input, "-o", out, "--subdivide", "8", "--quiet"});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_NE(r.err.find("--subdivide 8 would make about"), std::string::npos) << r.err;
    EXPECT_FALSE(inkfin_test::file_exists(out));
}

class SurfaceRealMeshTest : public ::testing::TestWithParam<const char*> {};

TEST_P(SurfaceRealMeshTest, FieldIsUnitTangentAndFiniteAndTheFileValidates) {
    const std::string input = cli_test::testdata(std::string("real/") + GetParam());
    if (input.empty()) GTEST_SKIP() << "../shared/testdata is not here";
    const std::string out = fresh_dir("realfield") + "/mesh.emesh";
    auto r = inkbake({input, "-o", out, "--field", "--marks", "2000", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    auto v = emesh({"validate", out});
    EXPECT_EQ(v.exit_code, 0) << v.err;
    expect_field_contract(out);
    EXPECT_EQ(dump(out, "marks")["ids"].size(), 2000u);
}

// Open, non-manifold, quad-dominant, genus 1, with holes, and a scanned one.
INSTANTIATE_TEST_SUITE_P(SharedTestdata, SurfaceRealMeshTest,
                         ::testing::Values("spot.obj", "cube_no_bottom.obj", "plane_holes.obj", "quadknot.obj",
                                           "sword-quad-dominant.obj", "bunny.ply", "cow.obj", "suzanne.obj"),
                         [](const auto& info) {
                             std::string n = info.param;
                             for (char& c : n)
                                 if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });
