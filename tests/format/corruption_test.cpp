// Corrupt files: every truncation and every single-byte change in the header and table must give
// an error value (never a crash, never a read outside the buffer: this file also runs under ASan).
#include <gtest/gtest.h>

#include <cstring>

#include "emesh.h"
#include "sample_files.h"

using format_test::AlignedBytes;

namespace {

emesh::Header header_of(const std::vector<uint8_t>& bytes) {
    emesh::Header h;
    std::memcpy(&h, bytes.data(), sizeof h);
    return h;
}

}  // namespace

TEST(Corruption, EveryTruncationIsRefusedByOpenAndValidate) {
    const std::vector<uint8_t> bytes = format_test::cube_file();
    for (size_t len = 0; len < bytes.size(); ++len) {
        AlignedBytes cut(bytes, len);
        emesh::View view;
        emesh::Error e = emesh::open(cut.data(), len, view);
        ASSERT_TRUE(e) << "length " << len;
        ASSERT_TRUE(e.code == emesh::ErrorCode::truncated || e.code == emesh::ErrorCode::bad_magic) << len << ": " << e.message;
        ASSERT_FALSE(emesh::validate(cut.data(), len).empty()) << "length " << len;
    }
}

TEST(Corruption, TruncationMessageNamesBothSizes) {
    const std::vector<uint8_t> bytes = format_test::cube_file();
    AlignedBytes cut(bytes, 5000);
    emesh::View view;
    emesh::Error e = emesh::open(cut.data(), 5000, view);
    EXPECT_EQ(e.code, emesh::ErrorCode::truncated);
    EXPECT_EQ(e.message, "file has 5000 bytes, header.file_size says " + std::to_string(bytes.size()));
}

TEST(Corruption, EveryByteFlipInHeaderOrTableIsCaughtByValidate) {
    const std::vector<uint8_t> bytes = format_test::cube_file();
    const emesh::Header h = header_of(bytes);
    const size_t table_end = h.table_offset + size_t(h.section_count) * h.entry_size;
    for (size_t pos = 0; pos < table_end; ++pos) {
        for (uint8_t mask : {uint8_t(0x01), uint8_t(0x80), uint8_t(0xFF)}) {
            AlignedBytes flipped(bytes);
            flipped.data()[pos] ^= mask;
            emesh::View view;
            (void)emesh::open(flipped.data(), flipped.size, view);  // must not crash
            EXPECT_FALSE(emesh::validate(flipped.data(), flipped.size).empty())
                << "byte " << pos << " ^ " << int(mask) << " went unnoticed";
        }
    }
}

TEST(Corruption, FlippedPayloadByteIsAHashMismatchNamingTheSection) {
    const std::vector<uint8_t> bytes = format_test::cube_file();
    AlignedBytes file(bytes);
    emesh::View view;
    ASSERT_FALSE(emesh::open(file.data(), file.size, view));
    const emesh::SectionEntry* tris = view.find(emesh::kTagTriangles);
    AlignedBytes flipped(bytes);
    flipped.data()[tris->offset] ^= 0x01;  // index 0 -> 1: still in range, so open() accepts it
    ASSERT_FALSE(emesh::open(flipped.data(), flipped.size, view));
    auto problems = emesh::validate(flipped.data(), flipped.size);
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems[0].code, emesh::ErrorCode::hash_mismatch);
    EXPECT_NE(problems[0].message.find("(TRIS)"), std::string::npos) << problems[0].message;
}

TEST(Corruption, OutOfRangeTriangleIndexIsRefusedByOpen) {
    std::vector<uint8_t> bytes = format_test::cube_file();
    AlignedBytes file(bytes);
    emesh::View view;
    ASSERT_FALSE(emesh::open(file.data(), file.size, view));
    const uint64_t offset = view.find(emesh::kTagTriangles)->offset + 5 * sizeof(emesh::Triangle) + 4;
    const uint32_t bad = 8;  // one past the last vertex
    std::memcpy(bytes.data() + offset, &bad, 4);
    AlignedBytes broken(bytes);
    emesh::Error e = emesh::open(broken.data(), broken.size, view);
    EXPECT_EQ(e.code, emesh::ErrorCode::index_out_of_range);
    EXPECT_EQ(e.message, "TRIS[5].v[1] = 8, only 8 vertices");
}

TEST(Corruption, EdgeFaceIndexOutOfRangeIsRefusedByOpen) {
    std::vector<uint8_t> bytes = format_test::cube_file();
    AlignedBytes file(bytes);
    emesh::View view;
    ASSERT_FALSE(emesh::open(file.data(), file.size, view));
    const uint64_t offset = view.find(emesh::kTagEdges)->offset + 3 * sizeof(emesh::Edge) + offsetof(emesh::Edge, f1);
    const uint32_t bad = 1000;
    std::memcpy(bytes.data() + offset, &bad, 4);
    AlignedBytes broken(bytes);
    emesh::Error e = emesh::open(broken.data(), broken.size, view);
    EXPECT_EQ(e.code, emesh::ErrorCode::index_out_of_range);
    EXPECT_EQ(e.message, "EDGE[3].f1 = 1000, limit 12");
}

// open() first checks every index in one branch-free pass and only then names the bad ones: each
// field, just past its limit, must be caught by that pass (a miss would open the file).
TEST(Corruption, EveryEdgeIndexFieldJustPastItsLimitIsRefused) {
    const std::vector<uint8_t> good = format_test::cube_file();
    struct Field {
        const char* name;
        size_t offset;
        uint32_t value;  // cube: 8 vertices, 12 triangles
    };
    const Field fields[] = {{"v0", offsetof(emesh::Edge, v0), 8}, {"v1", offsetof(emesh::Edge, v1), 8},
                            {"v2", offsetof(emesh::Edge, v2), 8}, {"v3", offsetof(emesh::Edge, v3), 8},
                            {"f0", offsetof(emesh::Edge, f0), 12}, {"f1", offsetof(emesh::Edge, f1), 12},
                            // "No second face" is only allowed where there is none.
                            {"v3", offsetof(emesh::Edge, v3), emesh::kNoIndex}};
    for (const Field& field : fields) {
        std::vector<uint8_t> bytes = good;
        AlignedBytes file(bytes);
        emesh::View view;
        ASSERT_FALSE(emesh::open(file.data(), file.size, view));
        const uint64_t offset = view.find(emesh::kTagEdges)->offset + 5 * sizeof(emesh::Edge) + field.offset;
        std::memcpy(bytes.data() + offset, &field.value, 4);
        AlignedBytes broken(bytes);
        emesh::Error e = emesh::open(broken.data(), broken.size, view);
        EXPECT_EQ(e.code, emesh::ErrorCode::index_out_of_range) << field.name << " = " << field.value;
        EXPECT_EQ(e.message.rfind(std::string("EDGE[5].") + field.name + " = ", 0), 0u) << e.message;
    }
}

TEST(Corruption, AnEdgeWithNeitherSecondFaceNorOppositeVertexOpens) {
    // A boundary edge: f1 and v3 both "none" is the valid encoding the fast check must let through.
    std::vector<uint8_t> bytes = format_test::cube_file();
    AlignedBytes file(bytes);
    emesh::View view;
    ASSERT_FALSE(emesh::open(file.data(), file.size, view));
    const uint64_t edge = view.find(emesh::kTagEdges)->offset + 5 * sizeof(emesh::Edge);
    const uint32_t none = emesh::kNoIndex;
    std::memcpy(bytes.data() + edge + offsetof(emesh::Edge, f1), &none, 4);
    std::memcpy(bytes.data() + edge + offsetof(emesh::Edge, v3), &none, 4);
    AlignedBytes boundary(bytes);
    EXPECT_FALSE(emesh::open(boundary.data(), boundary.size, view));
}

TEST(Corruption, HugeCountIsRefusedWithoutOverflow) {
    std::vector<uint8_t> bytes = format_test::cube_file();
    const emesh::Header h = header_of(bytes);
    // Claim 2^61 vertices: count * stride overflows 64 bits, which must be caught, not wrapped.
    emesh::SectionEntry e;
    std::memcpy(&e, bytes.data() + h.table_offset, sizeof e);
    e.count = uint64_t(1) << 61;
    std::memcpy(bytes.data() + h.table_offset, &e, sizeof e);
    format_test::rehash_table(bytes);
    AlignedBytes broken(bytes);
    emesh::View view;
    emesh::Error err = emesh::open(broken.data(), broken.size, view);
    EXPECT_EQ(err.code, emesh::ErrorCode::size_mismatch) << err.message;
}

TEST(Corruption, SectionRunningPastTheEndIsOutOfRange) {
    std::vector<uint8_t> bytes = format_test::cube_file();
    const emesh::Header h = header_of(bytes);
    emesh::SectionEntry e;
    std::memcpy(&e, bytes.data() + h.table_offset, sizeof e);
    e.offset = UINT64_MAX - 4095;  // aligned, and offset + size would wrap around
    std::memcpy(bytes.data() + h.table_offset, &e, sizeof e);
    format_test::rehash_table(bytes);
    AlignedBytes broken(bytes);
    emesh::View view;
    EXPECT_EQ(emesh::open(broken.data(), broken.size, view).code, emesh::ErrorCode::section_out_of_range);
}

TEST(Corruption, MisalignedBufferIsAnErrorNotACrash) {
    const std::vector<uint8_t> bytes = format_test::cube_file();
    AlignedBytes file(bytes);  // 8-aligned storage with at least 8 spare bytes at the end
    std::memmove(file.data() + 1, file.data(), bytes.size());
    emesh::View view;
    EXPECT_EQ(emesh::open(file.data() + 1, bytes.size(), view).code, emesh::ErrorCode::bad_value);
}
