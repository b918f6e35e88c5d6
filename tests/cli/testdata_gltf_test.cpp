// glTF through the whole tool: a Draco-compressed box bakes to the same topology as the plain one.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "cli_support.h"

namespace {

using Triangle = std::array<std::array<long, 3>, 3>;

// The baked triangles as position triples, snapped to a grid coarse enough to absorb Draco's
// quantization, each rotated to start at its smallest corner, sorted: comparable across files.
std::vector<Triangle> triangle_set(const std::string& emesh_path, double grid) {
    auto v = cli_test::emesh({"dump", emesh_path, "vertices", "--json"});
    auto t = cli_test::emesh({"dump", emesh_path, "triangles", "--json"});
    EXPECT_EQ(v.exit_code, 0);
    EXPECT_EQ(t.exit_code, 0);
    const nlohmann::json pos = nlohmann::json::parse(v.out)["positions"];
    const nlohmann::json tris = nlohmann::json::parse(t.out);  // named: a temporary would die before the loop
    std::vector<Triangle> out;
    for (const auto& tri : tris["triangles"]) {
        Triangle q;
        for (int k = 0; k < 3; ++k)
            for (int a = 0; a < 3; ++a) q[k][a] = std::lround(pos[tri[k].get<size_t>()][a].get<double>() / grid);
        std::rotate(q.begin(), std::min_element(q.begin(), q.end()), q.end());
        out.push_back(q);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST(GltfTestdata, BoxAndDracoBoxBakeToTheSameTopology) {
    const std::string plain = cli_test::testdata("gltf/Box.glb"), draco = cli_test::testdata("gltf/Box_Draco.glb");
    if (plain.empty()) GTEST_SKIP() << "../shared/testdata is not here";
    const std::string dir = inkfin_test::fresh_dir("draco");
    ASSERT_EQ(cli_test::inkbake({plain, "-o", dir + "/plain.emesh"}).exit_code, 0);
    auto r = cli_test::inkbake({draco, "-o", dir + "/draco.emesh"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json a = cli_test::info_json(dir + "/plain.emesh"), b = cli_test::info_json(dir + "/draco.emesh");
    for (const char* key : {"vertices", "triangles", "edges", "boundary_edges", "nonmanifold_edges"}) EXPECT_EQ(a[key], b[key]) << key;
    EXPECT_EQ(a["vertices"], 8);
    EXPECT_EQ(a["triangles"], 12);
    EXPECT_EQ(a["boundary_edges"], 0);
    EXPECT_EQ(triangle_set(dir + "/plain.emesh", 1e-2), triangle_set(dir + "/draco.emesh", 1e-2));
}

TEST(GltfTestdata, SampleModelsBakeAndValidate) {
    if (cli_test::testdata("gltf").empty()) GTEST_SKIP() << "../shared/testdata is not here";
    for (const char* name : {"gltf/Duck.glb", "gltf/Fox.glb", "gltf/RiggedSimple.glb", "gltf/monkey.glb",
                             "gltf/simple_skin.gltf", "gltf/AnimatedMorphCube/AnimatedMorphCube.gltf",
                             "gltf/BoxMetaDraco/BoxMetaDraco.gltf", "gltf/BoxTextured-glTF-Embedded/BoxTextured.gltf"}) {
        SCOPED_TRACE(name);
        const std::string out = inkfin_test::fresh_dir("gltf") + "/m.emesh";
        auto r = cli_test::inkbake({cli_test::testdata(name), "-o", out, "--quiet"});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(cli_test::emesh({"validate", out}).exit_code, 0);
        EXPECT_GT(cli_test::info_json(out)["triangles"].get<int>(), 0);
    }
}
