// tests/format/golden/cube_v1.emesh was written by the v1.0 writer and is never regenerated:
// every later version of the reader must still read it. (Set INKFIN_WRITE_GOLDEN=1 once to
// create it; never to "fix" a failing test.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>

#include "emesh.h"
#include "sample_files.h"

namespace {
const std::string kGolden = std::string(INKFIN_TESTS_DIR) + "/format/golden/cube_v1.emesh";
}

TEST(Golden, Version1CubeStillReadsAndValidates) {
    if (std::getenv("INKFIN_WRITE_GOLDEN")) {
        std::vector<uint8_t> bytes = format_test::cube_file();
        std::ofstream(kGolden, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    }
    emesh::MappedFile file;
    ASSERT_FALSE(file.map(kGolden)) << kGolden;
    emesh::View view;
    emesh::Error e = emesh::open(file.data(), file.size(), view);
    ASSERT_FALSE(e) << e.message;
    EXPECT_EQ(view.header->major, 1);
    EXPECT_EQ(view.header->minor, 0);
    EXPECT_EQ(view.vertices.size, 8u);
    EXPECT_EQ(view.triangles.size, 12u);
    EXPECT_EQ(view.edges.size, 18u);
    EXPECT_EQ(view.evos.size, 18u);
    EXPECT_EQ(view.vertices[5].position[0], 1.0f);
    EXPECT_EQ(view.vertices[5].position[1], -1.0f);
    EXPECT_EQ(view.vertices[5].position[2], 1.0f);
    EXPECT_EQ(view.triangles[1].v[0], 0u);
    EXPECT_EQ(view.triangles[1].v[1], 3u);
    EXPECT_EQ(view.triangles[1].v[2], 1u);
    std::vector<emesh::Error> problems = emesh::validate(file.data(), file.size());
    EXPECT_TRUE(problems.empty()) << problems.front().message;
}

TEST(Golden, TodaysWriterStillWritesTheV1Layout) {
    // If this fails after an intended format change, bump the minor version and keep the golden
    // file: the test above is the promise, this one only catches accidental layout drift.
    emesh::MappedFile file;
    ASSERT_FALSE(file.map(kGolden));
    std::vector<uint8_t> bytes = format_test::cube_file();
    ASSERT_EQ(bytes.size(), file.size());
    EXPECT_EQ(0, std::memcmp(bytes.data(), file.data(), bytes.size()));
}
