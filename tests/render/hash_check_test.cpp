// emesh::HashCheck, the viewer's parallel hash check: the same answer on any number of threads,
// naming the first section (in table order) that differs and counting the others, the table
// before any section. Hashes to compare against are computed with emesh::xxh64 one by one.
#include <cstring>

#include <gtest/gtest.h>

#include "emesh.h"
#include "test_meshes.h"
#include "verify_hashes.h"

namespace inkfin_test {
namespace {

struct Opened {
    std::vector<uint8_t> bytes;
    emesh::View view;
};

// Sections flipped by index (one bit of their first byte each), then opened.
Opened sphere_with_flipped_sections(const std::vector<size_t>& sections) {
    Opened file{to_emesh_bytes(make_uv_sphere(32, 16)), {}};
    EXPECT_FALSE(emesh::open(file.bytes.data(), file.bytes.size(), file.view));
    for (size_t s : sections) file.bytes[size_t(file.view.sections[s].offset)] ^= 0x01;
    EXPECT_FALSE(emesh::open(file.bytes.data(), file.bytes.size(), file.view));
    return file;
}

TEST(HashCheck, AValidFilePassesOnAnyNumberOfThreads) {
    const Opened file = sphere_with_flipped_sections({});
    for (unsigned threads : {0u, 1u, 2u, 3u, 16u}) {
        const emesh::Error error = emesh::verify_hashes(file.view, threads);
        EXPECT_FALSE(error) << threads << " threads: " << error.message;
    }
}

TEST(HashCheck, NamesTheFirstDifferingSectionAndCountsTheRest) {
    for (unsigned threads : {1u, 4u}) {
        SCOPED_TRACE(std::to_string(threads) + " threads");
        Opened file = sphere_with_flipped_sections({3});
        emesh::Error error = emesh::verify_hashes(file.view, threads);
        EXPECT_EQ(error.code, emesh::ErrorCode::hash_mismatch);
        const emesh::SectionEntry& evos = file.view.sections[3];
        char expected[128];
        std::snprintf(expected, sizeof expected, "section 3 (EVOS): payload hash %016llx, the table says %016llx",
                      static_cast<unsigned long long>(emesh::xxh64(file.bytes.data() + evos.offset, size_t(evos.size))),
                      static_cast<unsigned long long>(evos.hash));
        EXPECT_EQ(error.message, expected);

        file = sphere_with_flipped_sections({3, 1});
        error = emesh::verify_hashes(file.view, threads);
        EXPECT_EQ(error.message.rfind("section 1 (TRIS): ", 0), 0u) << error.message;
        EXPECT_NE(error.message.find("(and 1 more section)"), std::string::npos) << error.message;

        file = sphere_with_flipped_sections({0, 2, 3});
        error = emesh::verify_hashes(file.view, threads);
        EXPECT_EQ(error.message.rfind("section 0 (VERT): ", 0), 0u) << error.message;
        EXPECT_NE(error.message.find("(and 2 more sections)"), std::string::npos) << error.message;
    }
}

TEST(HashCheck, TheTableComesFirst) {
    Opened file = sphere_with_flipped_sections({2});
    emesh::Header header;
    std::memcpy(&header, file.bytes.data(), sizeof header);
    file.bytes[size_t(header.table_offset) + offsetof(emesh::SectionEntry, hash)] ^= 0x80;  // VERT's hash field
    const emesh::Error error = emesh::verify_hashes(file.view, 2);
    EXPECT_EQ(error.code, emesh::ErrorCode::hash_mismatch);
    EXPECT_EQ(error.message.rfind("the header and section table hash to ", 0), 0u) << error.message;
}

// The check runs while the caller works; dropping it without wait() joins its threads.
TEST(HashCheck, DroppedUnwaitedIsSafe) {
    const Opened file = sphere_with_flipped_sections({});
    { emesh::HashCheck check(file.view, 4); }
    emesh::HashCheck check(file.view, 4);
    EXPECT_FALSE(check.wait());
}

}  // namespace
}  // namespace inkfin_test
