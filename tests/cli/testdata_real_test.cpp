// Every mesh of ../shared/testdata/real: the counts `emesh info` reports equal an independent
// count of the input file, the output validates, and closed manifold meshes have the Euler
// characteristic of their genus.
#include <gtest/gtest.h>

#include <map>

#include "cli_support.h"
#include "independent_count.h"

namespace {

struct RealMesh {
    const char* file;
    int genus;  // for closed manifold meshes; -1 where the mesh is open or non-manifold
};

// Genus by inspection of the models (a knot is a torus, the rest are spheres). cow.obj has every
// edge on two triangles but is pinched at a vertex (V - E + F = 1), so it is not a closed manifold.
const RealMesh kRealMeshes[] = {
    {"alligator.obj", -1}, {"beetle.obj", -1}, {"bun_zipper.ply", -1}, {"bunny.ply", -1},
    {"camel_b.obj", -1}, {"cheburashka.obj", 0}, {"cow.obj", -1}, {"cube_no_bottom.obj", -1},
    {"decimated-max.obj", 0}, {"demosthenes-low-res.obj", -1}, {"elephant.obj", 0}, {"homer.obj", 0},
    {"horse_quad.obj", 0}, {"human_neutral.obj", -1}, {"mountain.obj", -1}, {"plane_holes.obj", -1},
    {"quadknot.obj", 1}, {"spot.obj", 0}, {"stanford-bunny.obj", -1}, {"suzanne.obj", -1},
    {"suzanne.ply", -1}, {"sword-quad-dominant.obj", -1}, {"teapot.obj", -1}, {"woody.obj", -1},
};

// Names the file in ctest's output instead of the bytes of the struct.
void PrintTo(const RealMesh& mesh, std::ostream* os) { *os << mesh.file; }

class RealMeshTest : public ::testing::TestWithParam<RealMesh> {};

std::string name_of(const ::testing::TestParamInfo<RealMesh>& info) {
    std::string n = info.param.file;
    for (char& c : n)
        if (!isalnum(static_cast<unsigned char>(c))) c = '_';
    return n;
}

}  // namespace

TEST_P(RealMeshTest, CountsMatchAnIndependentCountAndTheFileValidates) {
    const std::string input = cli_test::testdata(std::string("real/") + GetParam().file);
    if (input.empty()) GTEST_SKIP() << "../shared/testdata is not here";
    const std::string out = inkfin_test::fresh_dir("real") + "/mesh.emesh";
    auto r = cli_test::inkbake({input, "-o", out, "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_EQ(cli_test::emesh({"validate", out}).exit_code, 0);

    cli_test::MeshCounts expected;
    std::string error;
    ASSERT_TRUE(cli_test::count_mesh_file(input, expected, error)) << error;
    nlohmann::json info = cli_test::info_json(out);
    EXPECT_EQ(info["vertices"], expected.vertices);
    EXPECT_EQ(info["triangles"], expected.triangles);
    EXPECT_EQ(info["edges"], expected.edges);
    EXPECT_EQ(info["boundary_edges"], expected.boundary_edges);
    EXPECT_EQ(info["nonmanifold_edges"], expected.nonmanifold_edges);

    if (GetParam().genus >= 0) {
        ASSERT_EQ(expected.boundary_edges, 0u);
        ASSERT_EQ(expected.nonmanifold_edges, 0u);
        const int64_t chi = int64_t(expected.vertices) - int64_t(expected.edges) + int64_t(expected.triangles);
        const int64_t components = info["metadata"]["stats"]["components"].get<int64_t>();
        EXPECT_EQ(components, 1);
        EXPECT_EQ(chi, 2 * components - 2 * GetParam().genus) << "V - E + F = 2 - 2g";
        // A closed, consistently oriented mesh has no edge of disagreeing winding left.
        EXPECT_EQ(info["inconsistent_edges"], 0);
    }
}

INSTANTIATE_TEST_SUITE_P(SharedTestdata, RealMeshTest, ::testing::ValuesIn(kRealMeshes), name_of);
