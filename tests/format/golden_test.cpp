// tests/format/golden/cube_v1.emesh was written by the v1.0 writer and is never regenerated:
// every later version of the reader must still read it. (Set INKFIN_WRITE_GOLDEN=1 once to
// create it; never to "fix" a failing test.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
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
    // The one thing the golden file breaks: its edges are in the order the sample first met
    // them, not sorted as SPEC.md requires (written before the validator checked the order).
    // Every other rule holds; the reader's promise above is what it is kept for.
    std::vector<emesh::Error> problems = emesh::validate(file.data(), file.size());
    ASSERT_EQ(problems.size(), 1u) << problems.front().message;
    EXPECT_EQ(problems[0].code, emesh::ErrorCode::edges_unsorted);
    EXPECT_EQ(problems[0].message, "8 edges out of order (first EDGE[2]: (0, 3) after (2, 3))");
}

TEST(Golden, TodaysWriterStillWritesTheV1Layout) {
    // If this fails after an intended format change, bump the minor version and keep the golden
    // file: the test above is the promise, this one only catches accidental layout drift. The
    // sample now sorts its edges, so EDGE and EVOS hold the golden file's records in another
    // order (and so other hashes); every other byte is the same.
    emesh::MappedFile file;
    ASSERT_FALSE(file.map(kGolden));
    std::vector<uint8_t> bytes = format_test::cube_file();
    ASSERT_EQ(bytes.size(), file.size());
    emesh::View golden, today;
    ASSERT_FALSE(emesh::open(file.data(), file.size(), golden));
    format_test::AlignedBytes aligned(bytes);
    ASSERT_FALSE(emesh::open(aligned.data(), aligned.size, today));
    auto same_bytes = [&](uint64_t begin, uint64_t end) {
        return std::memcmp(file.data() + begin, aligned.data() + begin, size_t(end - begin)) == 0;
    };
    EXPECT_TRUE(same_bytes(0, offsetof(emesh::Header, table_hash)));
    EXPECT_TRUE(same_bytes(offsetof(emesh::Header, table_hash) + 8, sizeof(emesh::Header)));
    ASSERT_EQ(golden.sections.size, today.sections.size);
    for (size_t i = 0; i < golden.sections.size; ++i) {
        const emesh::SectionEntry &g = golden.sections[i], &t = today.sections[i];
        EXPECT_EQ(0, std::memcmp(&g, &t, offsetof(emesh::SectionEntry, hash))) << "entry " << i;
        const bool reordered = g.tag == emesh::kTagEdges || g.tag == emesh::kTagEvos;
        if (!reordered) {
            EXPECT_EQ(g.hash, t.hash) << "entry " << i;
            EXPECT_TRUE(same_bytes(g.offset, g.offset + g.size)) << "entry " << i;
        }
    }
    // The same edge records and EVOs, paired the same way, in another order.
    auto records = [](const emesh::View& v) {
        std::vector<std::vector<uint8_t>> out;
        for (size_t i = 0; i < v.edges.size; ++i) {
            const auto* e = reinterpret_cast<const uint8_t*>(&v.edges[i]);
            const auto* o = reinterpret_cast<const uint8_t*>(&v.evos[i]);
            std::vector<uint8_t> r(e, e + sizeof(emesh::Edge));
            r.insert(r.end(), o, o + sizeof(emesh::Evo));
            out.push_back(r);
        }
        std::sort(out.begin(), out.end());
        return out;
    };
    EXPECT_EQ(records(golden), records(today));
}
