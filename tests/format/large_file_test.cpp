// A file whose sections lie beyond 4 GiB: offsets and sizes are 64-bit all the way through
// MappedFile and open(). The file is sparse (the gap is a hole), so it costs no disk; a decoy copy
// of the sections sits at the offsets a 32-bit truncation would produce, with different values,
// so reading the wrong place fails the comparison instead of passing by luck.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "emesh.h"
#include "sample_files.h"

namespace {

constexpr uint64_t kShift = uint64_t(1) << 32;  // every section moves up by exactly 4 GiB

bool write_at(int fd, const void* data, size_t size, uint64_t offset) {
    const auto* bytes = static_cast<const uint8_t*>(data);
    while (size > 0) {
        const ssize_t n = pwrite(fd, bytes, size, off_t(offset));
        if (n <= 0) return false;
        bytes += n;
        size -= size_t(n);
        offset += uint64_t(n);
    }
    return true;
}

TEST(LargeFile, SectionsBeyondFourGibibytesAreReadFromTheirRealOffsets) {
    std::vector<uint8_t> original = format_test::cube_file();
    emesh::Header header;
    std::memcpy(&header, original.data(), sizeof header);
    std::vector<uint8_t> moved = original;
    for (uint32_t i = 0; i < header.section_count; ++i) {
        auto* entry = reinterpret_cast<emesh::SectionEntry*>(moved.data() + header.table_offset + i * header.entry_size);
        entry->offset += kShift;
    }
    const uint64_t file_size = header.file_size + kShift;
    std::memcpy(moved.data() + offsetof(emesh::Header, file_size), &file_size, sizeof file_size);
    format_test::rehash_table(moved);

    // The decoy: the original payloads at the low offsets, every vertex position doubled.
    std::vector<uint8_t> decoy = original;
    const format_test::AlignedBytes aligned_original(original);
    emesh::View original_view;
    ASSERT_FALSE(emesh::open(aligned_original.data(), original.size(), original_view));
    const emesh::SectionEntry* vertices = original_view.find(emesh::kTagVertices);
    ASSERT_NE(vertices, nullptr);
    for (uint64_t v = 0; v < vertices->count; ++v)
        for (int a = 0; a < 3; ++a) {
            float* position = reinterpret_cast<float*>(decoy.data() + vertices->offset + v * sizeof(emesh::Vertex)) + a;
            *position *= 2.0f;
        }

    const std::string path = ::testing::TempDir() + "/beyond_4gib.emesh";
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ASSERT_GE(fd, 0);
    const size_t table_end = size_t(header.table_offset + uint64_t(header.section_count) * header.entry_size);
    bool written = write_at(fd, moved.data(), table_end, 0) &&
                   write_at(fd, decoy.data() + table_end, decoy.size() - table_end, table_end) &&
                   write_at(fd, original.data() + table_end, original.size() - table_end, table_end + kShift);
    written = written && ftruncate(fd, off_t(file_size)) == 0;
    ::close(fd);
    if (!written) {
        std::remove(path.c_str());
        GTEST_SKIP() << "this file system cannot hold a sparse file over 4 GiB";
    }

    emesh::MappedFile file;
    ASSERT_FALSE(file.map(path));
    ASSERT_EQ(file.size(), file_size);
    emesh::View view;
    const emesh::Error error = emesh::open(file.data(), file.size(), view);
    ASSERT_FALSE(error) << error.message;
    EXPECT_GE(reinterpret_cast<const uint8_t*>(view.vertices.data) - file.data(), ptrdiff_t(kShift));
    ASSERT_EQ(view.vertices.size, original_view.vertices.size);
    ASSERT_EQ(view.triangles.size, original_view.triangles.size);
    ASSERT_EQ(view.evos.size, original_view.evos.size);
    EXPECT_EQ(0, std::memcmp(view.vertices.data, original_view.vertices.data, view.vertices.size * sizeof(emesh::Vertex)));
    EXPECT_EQ(0, std::memcmp(view.triangles.data, original_view.triangles.data, view.triangles.size * sizeof(emesh::Triangle)));
    EXPECT_EQ(0, std::memcmp(view.evos.data, original_view.evos.data, view.evos.size * sizeof(emesh::Evo)));
    // The far payloads hash to what the table says (the hashes were computed on the originals).
    for (const emesh::SectionEntry& entry : view.sections)
        EXPECT_EQ(emesh::xxh64(view.payload(entry), entry.size), entry.hash) << emesh::tag_name(entry.tag);
    EXPECT_FALSE(file.check_unchanged());
    file = emesh::MappedFile();
    std::remove(path.c_str());
}

}  // namespace
