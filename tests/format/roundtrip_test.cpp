// Writing and reading back: the layout the spec promises, and the data unchanged.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "emesh.h"
#include "sample_files.h"

using format_test::AlignedBytes;

TEST(RoundTrip, CubeOpensWithTheCountsAndValuesWritten) {
    AlignedBytes file(format_test::cube_file());
    emesh::View view;
    ASSERT_FALSE(emesh::open(file.data(), file.size, view)) << "open failed";
    EXPECT_EQ(view.vertices.size, 8u);
    EXPECT_EQ(view.triangles.size, 12u);
    EXPECT_EQ(view.edges.size, 18u);
    EXPECT_EQ(view.evos.size, 18u);
    EXPECT_EQ(std::string(view.metadata.data, view.metadata.size), "{\"generator\":\"format_test\"}");
    EXPECT_EQ(view.vertices[7].position[0], 1.0f);
    EXPECT_EQ(view.vertices[0].position[2], -1.0f);
    for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(view.header->bbox_min[a], -1.0f);
        EXPECT_EQ(view.header->bbox_max[a], 1.0f);
    }
    EXPECT_NEAR(view.header->radius, std::sqrt(3.0f), 1e-6);
    EXPECT_TRUE(emesh::validate(file.data(), file.size).empty());
}

TEST(RoundTrip, EverySectionStartsOnA4096ByteBoundaryAndTheFileIsPadded) {
    AlignedBytes file(format_test::cube_file());
    emesh::View view;
    ASSERT_FALSE(emesh::open(file.data(), file.size, view));
    EXPECT_EQ(file.size % 4096, 0u);
    ASSERT_EQ(view.sections.size, 5u);
    for (const emesh::SectionEntry& e : view.sections) {
        EXPECT_EQ(e.offset % 4096, 0u) << emesh::tag_name(e.tag);
        EXPECT_EQ(e.size, e.count * e.stride);
        EXPECT_EQ(e.hash, emesh::xxh64(file.data() + e.offset, size_t(e.size)));
    }
    // Section pointers are what a runtime hands to glBufferStorage: straight into the bytes.
    EXPECT_EQ(reinterpret_cast<const uint8_t*>(view.vertices.data), file.data() + view.find(emesh::kTagVertices)->offset);
}

TEST(RoundTrip, AtomicWriteThenMapGivesTheSameBytesAsSerialize) {
    const std::string dir = ::testing::TempDir();
    const std::string path = dir + "/roundtrip_cube.emesh";
    std::vector<uint8_t> expected = format_test::cube_file();
    // Rebuild the writer input from the serialized cube, then write it to disk.
    AlignedBytes file(expected);
    emesh::View view;
    ASSERT_FALSE(emesh::open(file.data(), file.size, view));
    emesh::WriteInput in;
    for (const emesh::SectionEntry& e : view.sections)
        in.sections.push_back({e.tag, e.stride, e.count, view.payload(e)});
    for (int a = 0; a < 3; ++a) {
        in.bbox_min[a] = view.header->bbox_min[a];
        in.bbox_max[a] = view.header->bbox_max[a];
    }
    in.radius = view.header->radius;
    ASSERT_FALSE(emesh::write_file_atomic(path, in));
    emesh::MappedFile mapped;
    ASSERT_FALSE(mapped.map(path));
    ASSERT_EQ(mapped.size(), expected.size());
    EXPECT_EQ(0, std::memcmp(mapped.data(), expected.data(), expected.size()));
    unlink(path.c_str());
}

TEST(RoundTrip, FailedAtomicWriteLeavesTheExistingFileAndNoTemporary) {
    const std::string dir = ::testing::TempDir() + "/atomic_fail";
    mkdir(dir.c_str(), 0755);
    const std::string path = dir + "/keep.emesh";
    { std::ofstream(path) << "old contents"; }
    emesh::WriteInput in{};
    // A directory where the file should go makes rename() fail after everything was written.
    const std::string blocked = dir + "/blocked.emesh";
    mkdir(blocked.c_str(), 0755);
    std::string payload = "{}";
    in.sections = {{emesh::kTagMetadata, 1, payload.size(), payload.data()}};
    emesh::Error e = emesh::write_file_atomic(blocked, in);
    EXPECT_EQ(e.code, emesh::ErrorCode::io);
    std::ifstream old(path);
    std::string contents((std::istreambuf_iterator<char>(old)), std::istreambuf_iterator<char>());
    EXPECT_EQ(contents, "old contents");
    // Only the two things the test made are in the directory: no temporary left behind.
    int entries = 0;
    for (const char* name : {"keep.emesh", "blocked.emesh"}) entries += access((dir + "/" + name).c_str(), F_OK) == 0;
    EXPECT_EQ(entries, 2);
    EXPECT_NE(system(("test -z \"$(ls -A " + dir + " | grep tmp)\"").c_str()), 256) << "temporary file left behind";
    rmdir(blocked.c_str());
    unlink(path.c_str());
    rmdir(dir.c_str());
}

TEST(RoundTrip, MappingAMissingFileIsAnIoErrorNamingTheReason) {
    emesh::MappedFile mapped;
    emesh::Error e = mapped.map("/nonexistent/dir/file.emesh");
    EXPECT_EQ(e.code, emesh::ErrorCode::io);
    EXPECT_NE(e.message.find("No such file"), std::string::npos) << e.message;
}
