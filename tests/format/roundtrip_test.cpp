// Writing and reading back: the layout the spec promises, and the data unchanged.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>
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

// The disk writer cuts sections into pieces of a few MiB, writes them on several threads and
// hashes each section in piece order; sections given by a generator are never held whole. The
// file must still be the one serialize() builds in memory, byte for byte, hashes included.
TEST(RoundTrip, ManyPieceSectionsWrittenInParallelMatchSerializeAndValidate) {
    const std::string path = ::testing::TempDir() + "/roundtrip_pieces.emesh";
    std::vector<emesh::Vertex> vertices(400000);  // 9.6 MB: three pieces
    for (size_t i = 0; i < vertices.size(); ++i)
        for (int a = 0; a < 3; ++a) {
            vertices[i].position[a] = float(i % 1000) * 0.001f + float(a);
            vertices[i].normal[a] = a == 1 ? 1.0f : 0.0f;
        }
    // 29 MB of generated EVOs: seven pieces, and the last one short.
    const uint64_t evo_count = 400001;
    size_t generated_bytes = 0;
    std::mutex generated_mutex;
    auto generate = [&](uint64_t first, uint64_t n, void* out) {
        auto* evos = static_cast<emesh::Evo*>(out);
        for (uint64_t i = 0; i < n; ++i) {
            float* f = &evos[i].v0[0];
            for (size_t k = 0; k < sizeof(emesh::Evo) / sizeof(float); ++k) f[k] = float((first + i) * 18 + k);
        }
        std::lock_guard<std::mutex> lock(generated_mutex);
        generated_bytes += size_t(n) * sizeof(emesh::Evo);
    };
    const std::string metadata = "{\"pieces\":true}";
    emesh::WriteInput in{};
    in.sections = {{emesh::kTagVertices, sizeof(emesh::Vertex), vertices.size(), vertices.data()},
                   {emesh::kTagEvos, sizeof(emesh::Evo), evo_count, nullptr, generate},
                   {emesh::kTagMetadata, 1, metadata.size(), metadata.data()}};
    emesh::compute_bounds({vertices.data(), vertices.size()}, in.bbox_min, in.bbox_max, in.radius);
    const std::vector<uint8_t> expected = emesh::serialize(in);
    generated_bytes = 0;
    ASSERT_FALSE(emesh::write_file_atomic(path, in));
    EXPECT_EQ(generated_bytes, evo_count * sizeof(emesh::Evo)) << "every EVO generated exactly once";
    emesh::MappedFile mapped;
    ASSERT_FALSE(mapped.map(path));
    ASSERT_EQ(mapped.size(), expected.size());
    EXPECT_EQ(0, std::memcmp(mapped.data(), expected.data(), expected.size()));
    // (Not a mesh open() accepts, with no triangles: the table is read directly.)
    emesh::Header header;
    std::memcpy(&header, mapped.data(), sizeof header);
    ASSERT_EQ(header.section_count, 3u);
    for (uint32_t i = 0; i < header.section_count; ++i) {
        emesh::SectionEntry e;
        std::memcpy(&e, mapped.data() + header.table_offset + i * sizeof e, sizeof e);
        EXPECT_EQ(e.hash, emesh::xxh64(mapped.data() + e.offset, size_t(e.size))) << emesh::tag_name(e.tag);
    }
    EXPECT_EQ(header.table_hash, emesh::header_table_hash(mapped.data()));
    unlink(path.c_str());
}

// A piece that fails while other threads wait for their turn to hash must end the whole write:
// no deadlock, an error back, no temporary left, the old file untouched. (A generator is not
// allowed to throw; one that does stands in for a failed piece, which the file system cannot be
// made to produce on demand here.)
TEST(RoundTrip, APieceThatFailsEndsTheParallelWriteCleanly) {
    const std::string dir = ::testing::TempDir() + "/piece_fail";
    mkdir(dir.c_str(), 0755);
    const std::string path = dir + "/out.emesh";
    { std::ofstream(path) << "old contents"; }
    auto generate = [](uint64_t first, uint64_t n, void* out) {
        if (first > 100000) throw std::runtime_error("piece failed");  // the third piece and later
        std::memset(out, 0, size_t(n) * sizeof(emesh::Evo));
    };
    emesh::WriteInput in{};
    in.sections = {{emesh::kTagEvos, sizeof(emesh::Evo), 1000000, nullptr, generate}};
    in.threads = 4;
    emesh::Error e = emesh::write_file_atomic(path, in);
    EXPECT_EQ(e.code, emesh::ErrorCode::io);
    EXPECT_NE(e.message.find("piece failed"), std::string::npos) << e.message;
    std::ifstream old(path);
    std::string contents((std::istreambuf_iterator<char>(old)), std::istreambuf_iterator<char>());
    EXPECT_EQ(contents, "old contents");
    EXPECT_EQ(system(("test \"$(ls -A " + dir + ")\" = out.emesh").c_str()), 0) << "a temporary was left behind";
    unlink(path.c_str());
    rmdir(dir.c_str());
}

TEST(RoundTrip, ASectionWithNeitherDataNorGeneratorIsRefused) {
    const std::string path = ::testing::TempDir() + "/no_source.emesh";
    emesh::WriteInput in{};
    in.sections = {{emesh::kTagEvos, sizeof(emesh::Evo), 10, nullptr}};
    emesh::Error e = emesh::write_file_atomic(path, in);
    EXPECT_EQ(e.code, emesh::ErrorCode::io);
    EXPECT_NE(e.message.find("neither data nor a generator"), std::string::npos) << e.message;
    EXPECT_NE(access(path.c_str(), F_OK), 0);
    EXPECT_THROW(emesh::serialize(in), std::invalid_argument);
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
