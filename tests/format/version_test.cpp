// The version policy: any minor version of major 1 is read (its unknown parts skipped); another
// major version is refused with its own error.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>

#include "emesh.h"
#include "sample_files.h"

using format_test::AlignedBytes;

namespace {

// The cube as a hypothetical writer of the next minor (1.4) would lay it out: a 256-byte header with new
// fields, 64-byte table entries with new fields, a new header flag, and a section v1.0 lacks.
std::vector<uint8_t> future_minor_file() {
    const std::string future_payload = "data of a section that version 1.0 does not know";
    emesh::SectionSource extra{emesh::make_tag('F', 'U', 'T', 'R'), 1, future_payload.size(), future_payload.data()};
    const std::vector<uint8_t> v10 = format_test::cube_file_with({extra});
    AlignedBytes old(v10);
    emesh::View view;
    EXPECT_FALSE(emesh::open(old.data(), old.size, view));

    std::vector<uint8_t> out(v10.size(), 0);
    emesh::Header h = *view.header;
    h.minor = emesh::kMinorVersion + 1;
    h.header_size = 256;
    h.table_offset = 256;
    h.entry_size = 64;
    h.flags = 0x4;
    std::memcpy(out.data(), &h, sizeof h);
    std::memset(out.data() + sizeof h, 0xAB, 256 - sizeof h);  // new header fields
    for (uint32_t i = 0; i < h.section_count; ++i) {
        const emesh::SectionEntry& e = view.sections[i];
        uint8_t* slot = out.data() + 256 + 64 * i;
        std::memcpy(slot, &e, sizeof e);
        std::memset(slot + sizeof e, 0xCD, 64 - sizeof e);  // new entry fields
        std::memcpy(out.data() + e.offset, view.payload(e), size_t(e.size));
    }
    const uint64_t hash = emesh::header_table_hash(out.data());
    std::memcpy(out.data() + offsetof(emesh::Header, table_hash), &hash, sizeof hash);
    return out;
}

}  // namespace

TEST(VersionPolicy, NewerMinorWithLongerHeaderEntriesAndUnknownSectionIsRead) {
    AlignedBytes file(future_minor_file());
    emesh::View view;
    emesh::Error e = emesh::open(file.data(), file.size, view);
    ASSERT_FALSE(e) << e.message;
    EXPECT_EQ(view.header->minor, emesh::kMinorVersion + 1);
    EXPECT_EQ(view.vertices.size, 8u);
    EXPECT_EQ(view.triangles.size, 12u);
    EXPECT_EQ(view.edges.size, 18u);
    // Longer entries cannot be exposed as a plain array; find() still walks them.
    EXPECT_TRUE(view.sections.empty());
    const emesh::SectionEntry* futr = view.find(emesh::make_tag('F', 'U', 'T', 'R'));
    ASSERT_NE(futr, nullptr);
    EXPECT_FALSE(emesh::is_known_tag(futr->tag));
    const std::vector<emesh::Error> problems = emesh::validate(file.data(), file.size);
    EXPECT_TRUE(problems.empty()) << problems.front().message;
}

TEST(VersionPolicy, AnotherMajorVersionIsRefusedWithItsOwnError) {
    std::vector<uint8_t> bytes = format_test::cube_file();
    const uint16_t major = 2;
    std::memcpy(bytes.data() + offsetof(emesh::Header, major), &major, 2);
    AlignedBytes file(bytes);
    emesh::View view;
    emesh::Error e = emesh::open(file.data(), file.size, view);
    EXPECT_EQ(e.code, emesh::ErrorCode::unsupported_major);
    EXPECT_EQ(e.message, "major version 2 is not supported (this reader reads version 1.x)");
}

TEST(VersionPolicy, SectionOrderDoesNotMatter) {
    // Write the cube with its sections in reverse order: the reader finds them by tag.
    AlignedBytes cube(format_test::cube_file());
    emesh::View view;
    ASSERT_FALSE(emesh::open(cube.data(), cube.size, view));
    emesh::WriteInput in;
    for (size_t i = view.sections.size; i-- > 0;) {
        const emesh::SectionEntry& e = view.sections[i];
        in.sections.push_back({e.tag, e.stride, e.count, view.payload(e)});
    }
    std::memcpy(in.bbox_min, view.header->bbox_min, 12);
    std::memcpy(in.bbox_max, view.header->bbox_max, 12);
    in.radius = view.header->radius;
    AlignedBytes reversed(emesh::serialize(in));
    emesh::View rview;
    ASSERT_FALSE(emesh::open(reversed.data(), reversed.size, rview));
    EXPECT_EQ(rview.sections[0].tag, emesh::kTagMetadata);
    EXPECT_EQ(0, std::memcmp(rview.triangles.data, view.triangles.data, 12 * sizeof(emesh::Triangle)));
    EXPECT_TRUE(emesh::validate(reversed.data(), reversed.size).empty());
}

TEST(VersionPolicy, MissingRequiredSectionIsNamed) {
    AlignedBytes cube(format_test::cube_file());
    emesh::View view;
    ASSERT_FALSE(emesh::open(cube.data(), cube.size, view));
    emesh::WriteInput in{};
    for (const emesh::SectionEntry& e : view.sections)
        if (e.tag != emesh::kTagEvos) in.sections.push_back({e.tag, e.stride, e.count, view.payload(e)});
    AlignedBytes file(emesh::serialize(in));
    emesh::Error e = emesh::open(file.data(), file.size, view);
    EXPECT_EQ(e.code, emesh::ErrorCode::missing_section);
    EXPECT_EQ(e.message, "required section EVOS is missing");
}
