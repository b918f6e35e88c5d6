// Bake, write, map, read back: what the file holds equals the in-memory mesh, and it validates.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>

#include "evo.h"
#include "soup_builders.h"

namespace {

template <class T, class A>
void expect_same(const std::vector<T, A>& mem, emesh::Span<T> file, const char* what) {
    ASSERT_EQ(mem.size(), file.size) << what;
    EXPECT_EQ(0, std::memcmp(mem.data(), file.data, mem.size() * sizeof(T))) << what;
}

}  // namespace

TEST(BakeRoundTrip, FileHoldsExactlyTheBakedMeshAndValidates) {
    inkbake::BakeOptions options;
    inkbake::BakedMesh m = bake_test::bake_ok(bake_test::uv_sphere(10, 16), options);
    const std::string path = ::testing::TempDir() + "/bake_roundtrip.emesh";
    const std::string meta = inkbake::bake_metadata("sphere.obj", options, m);
    ASSERT_FALSE(inkbake::write_baked(path, m, meta));
    emesh::MappedFile file;
    ASSERT_FALSE(file.map(path));
    emesh::View view;
    ASSERT_FALSE(emesh::open(file.data(), file.size(), view));
    expect_same(m.vertices, view.vertices, "vertices");
    expect_same(m.triangles, view.triangles, "triangles");
    expect_same(m.edges, view.edges, "edges");
    expect_same(inkbake::build_evos(m.edges, m.vertices), view.evos, "evos");  // streamed by the writer
    EXPECT_EQ(std::string(view.metadata.data, view.metadata.size), meta);
    std::vector<emesh::Error> problems = emesh::validate(file.data(), file.size());
    EXPECT_TRUE(problems.empty()) << problems.front().message;
    unlink(path.c_str());
}

TEST(BakeRoundTrip, SameInputGivesTheSameBytes) {
    const std::string a = ::testing::TempDir() + "/det_a.emesh", b = ::testing::TempDir() + "/det_b.emesh";
    for (const std::string& path : {a, b}) {
        inkbake::BakedMesh m = bake_test::bake_ok(bake_test::uv_sphere(7, 11));
        ASSERT_FALSE(inkbake::write_baked(path, m, inkbake::bake_metadata("s.obj", {}, m)));
    }
    emesh::MappedFile fa, fb;
    ASSERT_FALSE(fa.map(a));
    ASSERT_FALSE(fb.map(b));
    ASSERT_EQ(fa.size(), fb.size());
    EXPECT_EQ(0, std::memcmp(fa.data(), fb.data(), fa.size()));
    unlink(a.c_str());
    unlink(b.c_str());
}

TEST(BakeRoundTrip, MetadataIsJsonWithSourceOptionsAndCounts) {
    inkbake::BakedMesh m = bake_test::bake_ok(bake_test::cube_quads());
    const std::string meta = inkbake::bake_metadata("we\"ird\\name.obj", {}, m);
    EXPECT_NE(meta.find("\"source\":\"we\\\"ird\\\\name.obj\""), std::string::npos) << meta;
    EXPECT_NE(meta.find("\"triangles\":12"), std::string::npos) << meta;
    EXPECT_NE(meta.find("\"crease_angle\":40"), std::string::npos) << meta;
}
