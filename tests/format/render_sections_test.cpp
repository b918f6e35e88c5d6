// The 1.2 render sections RVTX, RMAP and RTRI (issue 13: hard surfaces keep their hard edges):
// a cube split into 24 render vertices round trips, the writer refuses what cannot be a file,
// open() refuses what could send the GPU outside a buffer, files without them are the bytes the
// 1.1 writer wrote, and the fuzz seeds that hold them are the files built here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>

#include "emesh.h"
#include "rule_mesh.h"
#include "sample_files.h"

using emesh::ErrorCode;
using format_test::AlignedBytes;
using format_test::listing;
using format_test::open_bytes;
using format_test::SplitCube;
using format_test::validate_bytes;

namespace {

// The split cube with its render sections given as plain sections, which the writer copies
// without the render rules of WriteInput's spans: how a test makes a file that breaks them.
std::vector<uint8_t> raw_split_cube(const std::function<void(SplitCube&)>& edit_data,
                                    const std::function<void(std::vector<emesh::SectionSource>&)>& edit_sections = nullptr) {
    SplitCube s = format_test::split_cube();
    if (edit_data) edit_data(s);
    emesh::WriteInput in = format_test::split_cube_input();
    in.render_vertices = {}, in.render_map = {}, in.render_triangles = {};
    in.sections.push_back({emesh::kTagRenderVertices, sizeof(emesh::Vertex), s.render_vertices.size(), s.render_vertices.data()});
    in.sections.push_back({emesh::kTagRenderMap, sizeof(uint32_t), s.render_map.size(), s.render_map.data()});
    in.sections.push_back({emesh::kTagRenderTriangles, sizeof(emesh::Triangle), s.render_triangles.size(), s.render_triangles.data()});
    if (edit_sections) edit_sections(in.sections);
    return emesh::serialize(in);
}

void erase_tag(std::vector<emesh::SectionSource>& sections, uint32_t tag) {
    for (auto it = sections.begin(); it != sections.end(); ++it)
        if (it->tag == tag) {
            sections.erase(it);
            return;
        }
    ADD_FAILURE() << "no " << emesh::tag_name(tag);
}

// The unit normal of a triangle from its corners' positions, as a renderer shading it flat would.
void face_normal(const emesh::View& view, const emesh::Triangle& t, double n[3]) {
    const float* p[3] = {view.vertices[t.v[0]].position, view.vertices[t.v[1]].position, view.vertices[t.v[2]].position};
    double a[3], b[3];
    for (int k = 0; k < 3; ++k) a[k] = double(p[1][k]) - p[0][k], b[k] = double(p[2][k]) - p[0][k];
    n[0] = a[1] * b[2] - a[2] * b[1], n[1] = a[2] * b[0] - a[0] * b[2], n[2] = a[0] * b[1] - a[1] * b[0];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k) n[k] /= len;
}

std::string read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(RenderSections, SplitCubeRoundTripsWithEveryCornerShadedByItsFace) {
    AlignedBytes file(format_test::split_cube_file());
    emesh::View view;
    const emesh::Error e = emesh::open(file.data(), file.size, view);
    ASSERT_FALSE(e) << e.message;
    EXPECT_EQ(view.header->minor, 2);
    EXPECT_EQ(view.vertices.size, 8u);  // the topology stays welded
    EXPECT_EQ(view.triangles.size, 12u);
    EXPECT_EQ(view.edges.size, 18u);
    ASSERT_EQ(view.render_vertices.size, 24u);
    ASSERT_EQ(view.render_map.size, 24u);
    ASSERT_EQ(view.render_triangles.size, 12u);
    // The writer put them after the other sections, in the order RVTX, RMAP, RTRI.
    ASSERT_EQ(view.sections.size, 8u);
    EXPECT_EQ(view.sections[5].tag, emesh::kTagRenderVertices);
    EXPECT_EQ(view.sections[6].tag, emesh::kTagRenderMap);
    EXPECT_EQ(view.sections[7].tag, emesh::kTagRenderTriangles);
    // Three render vertices per corner, at its position bit for bit.
    for (uint32_t r = 0; r < 24; ++r) {
        EXPECT_EQ(view.render_map[r], r / 3) << "RMAP[" << r << "]";
        EXPECT_EQ(0, std::memcmp(view.render_vertices[r].position, view.vertices[view.render_map[r]].position, 12)) << r;
    }
    // Every render triangle is its triangle, reaching the normal of its face at every corner.
    for (size_t t = 0; t < 12; ++t) {
        double n[3];
        face_normal(view, view.triangles[t], n);
        for (int k = 0; k < 3; ++k) {
            const uint32_t r = view.render_triangles[t].v[k];
            EXPECT_EQ(view.render_map[r], view.triangles[t].v[k]) << "RTRI[" << t << "].v[" << k << "]";
            for (int a = 0; a < 3; ++a) EXPECT_NEAR(view.render_vertices[r].normal[a], n[a], 1e-6) << t << " " << k;
        }
    }
    // The welded normals are still the smooth ones (the silhouette's), unlike any face's.
    EXPECT_NEAR(view.vertices[7].normal[0], 1 / std::sqrt(3.0), 1e-6);
    const std::vector<emesh::Error> problems = emesh::validate(file.data(), file.size);
    EXPECT_TRUE(problems.empty()) << listing(problems);
}

TEST(RenderSections, TheDiskWriterWritesWhatSerializeDoes) {
    const std::string path = ::testing::TempDir() + "/split_cube.emesh";
    ASSERT_FALSE(emesh::write_file_atomic(path, format_test::split_cube_input()));
    const std::vector<uint8_t> expected = format_test::split_cube_file();
    const std::string written = read_all(path);
    ASSERT_EQ(written.size(), expected.size());
    EXPECT_EQ(0, std::memcmp(written.data(), expected.data(), expected.size()));
    // And the spans write exactly what the same three sections given as plain sections do.
    EXPECT_EQ(raw_split_cube(nullptr), expected);
    unlink(path.c_str());
}

// XXH64 of the files the 1.1 writer (before render vertices) wrote for these inputs: a writer
// that knows 1.2 must still write those bytes when it is given no render sections.
TEST(RenderSections, WithoutThemTheWriterWritesThe11WritersBytes) {
    const std::vector<uint8_t> cube = format_test::cube_file();
    EXPECT_EQ(reinterpret_cast<const emesh::Header*>(cube.data())->minor, 0);
    EXPECT_EQ(cube.size(), 24576u);
    EXPECT_EQ(emesh::xxh64(cube.data(), cube.size()), 0x0b954dabb7c5d4afull);
    const std::vector<uint8_t> rule = format_test::write_rule_mesh(format_test::rule_mesh());  // FELD, SEED: 1.1
    EXPECT_EQ(reinterpret_cast<const emesh::Header*>(rule.data())->minor, 1);
    EXPECT_EQ(rule.size(), 32768u);
    EXPECT_EQ(emesh::xxh64(rule.data(), rule.size()), 0xe4f7e07e22e09721ull);
}

// A file inkbake wrote as 1.1 (FELD and SEED): read and validated as before, no render sections.
TEST(RenderSections, A11FileFromTheBakeStillReadsAndValidates) {
    emesh::MappedFile file;
    const std::string path = std::string(INKFIN_TESTS_DIR) + "/fuzz/seeds/emesh/tetrahedrons_field_marks.emesh";
    ASSERT_FALSE(file.map(path)) << path;
    emesh::View view;
    const emesh::Error e = emesh::open(file.data(), file.size(), view);
    ASSERT_FALSE(e) << e.message;
    EXPECT_EQ(view.header->minor, 1);
    EXPECT_FALSE(view.field.empty());
    EXPECT_EQ(view.render_vertices.data, nullptr);
    EXPECT_EQ(view.render_map.data, nullptr);
    EXPECT_EQ(view.render_triangles.data, nullptr);
    const std::vector<emesh::Error> problems = emesh::validate(file.data(), file.size());
    EXPECT_TRUE(problems.empty()) << listing(problems);
}

TEST(RenderSections, TheWriterRefusesRenderSectionsThatCannotBeAFile) {
    const SplitCube& s = format_test::split_cube();
    const std::string path = ::testing::TempDir() + "/refused.emesh";
    struct Case {
        const char* name;
        ErrorCode code;
        std::function<void(emesh::WriteInput&)> edit;
    } cases[] = {
        {"RMAP left out", ErrorCode::missing_section, [](emesh::WriteInput& in) { in.render_map = {}; }},
        {"only RTRI", ErrorCode::missing_section,
         [](emesh::WriteInput& in) { in.render_vertices = {}, in.render_map = {}; }},
        {"RMAP one short", ErrorCode::size_mismatch, [&](emesh::WriteInput& in) { in.render_map.size = s.render_map.size() - 1; }},
        {"RTRI one short of TRIS", ErrorCode::size_mismatch, [](emesh::WriteInput& in) { in.render_triangles.size = 11; }},
        {"RVTX also among the sections", ErrorCode::duplicate_section, [&](emesh::WriteInput& in) {
             in.sections.push_back({emesh::kTagRenderVertices, sizeof(emesh::Vertex), s.render_vertices.size(), s.render_vertices.data()});
         }},
    };
    for (const Case& c : cases) {
        emesh::WriteInput in = format_test::split_cube_input();
        c.edit(in);
        const emesh::Error e = emesh::write_file_atomic(path, in);
        EXPECT_EQ(e.code, c.code) << c.name << ": " << e.message;
        EXPECT_NE(access(path.c_str(), F_OK), 0) << c.name << ": a file was written";
        EXPECT_THROW(emesh::serialize(in), std::invalid_argument) << c.name;
    }
    emesh::WriteInput in = format_test::split_cube_input();
    in.render_map = {};
    EXPECT_EQ(emesh::write_file_atomic(path, in).message,
              "cannot write the render sections: render sections come all three or none: RVTX has 24 vertices, RMAP 0 entries, "
              "RTRI 12 triangles");
}

// Each check open() makes so that nothing drawn from the render sections leaves its buffer.
TEST(RenderSections, OpenRefusesWhatCouldIndexOutsideABuffer) {
    struct Case {
        const char* name;
        ErrorCode code;
        std::string message;
        std::vector<uint8_t> bytes;
    } cases[] = {
        {"RTRI index past RVTX", ErrorCode::index_out_of_range, "RTRI[5].v[1] = 24, only 24 render vertices",
         raw_split_cube([](SplitCube& s) { s.render_triangles[5].v[1] = 24; })},
        {"RMAP entry past VERT", ErrorCode::index_out_of_range, "RMAP[23] = 8, only 8 vertices",
         raw_split_cube([](SplitCube& s) { s.render_map[23] = 8; })},
        {"RMAP missing", ErrorCode::missing_section, "RVTX, RTRI without RMAP: the render sections come all three or none",
         raw_split_cube(nullptr, [](auto& sections) { erase_tag(sections, emesh::kTagRenderMap); })},
        {"RVTX missing", ErrorCode::missing_section, "RMAP, RTRI without RVTX: the render sections come all three or none",
         raw_split_cube(nullptr, [](auto& sections) { erase_tag(sections, emesh::kTagRenderVertices); })},
        {"only RVTX", ErrorCode::missing_section, "RVTX without RMAP, RTRI: the render sections come all three or none",
         raw_split_cube(nullptr, [](auto& sections) {
             erase_tag(sections, emesh::kTagRenderMap);
             erase_tag(sections, emesh::kTagRenderTriangles);
         })},
        {"RMAP shorter than RVTX", ErrorCode::size_mismatch, "RMAP has 23 entries, RVTX has 24 (one welded vertex per render vertex)",
         raw_split_cube([](SplitCube& s) { s.render_map.pop_back(); })},
        {"RTRI shorter than TRIS", ErrorCode::size_mismatch, "RTRI has 11 entries, TRIS has 12 (one render triangle per triangle)",
         raw_split_cube([](SplitCube& s) { s.render_triangles.pop_back(); })},
        {"RMAP of stride 8", ErrorCode::bad_stride, "section 6 (RMAP): stride 8, version 1 requires 4",
         raw_split_cube(nullptr, [](auto& sections) { sections[6].stride = 8, sections[6].count /= 2; })},
        {"RTRI twice", ErrorCode::duplicate_section, "section 8 (RTRI): a second RTRI section",
         raw_split_cube(nullptr, [](auto& sections) { sections.push_back(sections[7]); })},
    };
    for (const Case& c : cases) {
        const emesh::Error e = open_bytes(c.bytes);
        EXPECT_EQ(e.code, c.code) << c.name << ": " << e.message;
        EXPECT_EQ(e.message, c.message) << c.name;
        // validate() stops at the same problem: nothing behind it is safe to read.
        const std::vector<emesh::Error> problems = validate_bytes(c.bytes);
        ASSERT_FALSE(problems.empty()) << c.name;
        EXPECT_EQ(problems[0].code, c.code) << c.name << "\n" << listing(problems);
    }
}

// The rules open() leaves to validate() hold on the load path's side: a file breaking them opens.
TEST(RenderSections, TheValidatorNamesTheFirstOffenderAndTheLoadPathAcceptsIt) {
    const std::vector<uint8_t> bytes = raw_split_cube([](SplitCube& s) {
        std::swap(s.render_triangles[3].v[0], s.render_triangles[3].v[1]);  // corners of other welded vertices
        s.render_vertices[9].position[2] = 0.5f;
    });
    EXPECT_FALSE(open_bytes(bytes));
    const std::vector<emesh::Error> problems = validate_bytes(bytes);
    ASSERT_EQ(problems.size(), 2u) << listing(problems);
    EXPECT_EQ(problems[0].code, ErrorCode::render_position_mismatch);
    EXPECT_EQ(problems[0].message,
              "1 render vertices are not at their welded vertex's position bit for bit (first RVTX[9] against VERT[3] (RMAP[9]))");
    EXPECT_EQ(problems[1].code, ErrorCode::render_triangle_mismatch);
    EXPECT_EQ(problems[1].message.rfind("2 render triangle corners map to another welded vertex than TRIS's corner (first RTRI[3].v[0] = ", 0), 0u)
        << problems[1].message;
}

// Truncations and flipped header or table bytes of a 1.2 file are all caught, without a read
// outside the buffer (this file runs under ASan too).
TEST(RenderSections, EveryTruncationAndTableByteFlipOfTheSplitCubeIsCaught) {
    const std::vector<uint8_t> bytes = format_test::split_cube_file();
    for (size_t len = 0; len < bytes.size(); len += (len < 4096 ? 1 : 509)) {
        AlignedBytes cut(bytes, len);
        emesh::View view;
        ASSERT_TRUE(emesh::open(cut.data(), len, view)) << "length " << len;
        ASSERT_FALSE(emesh::validate(cut.data(), len).empty()) << "length " << len;
    }
    emesh::Header h;
    std::memcpy(&h, bytes.data(), sizeof h);
    for (size_t pos = 0; pos < h.table_offset + size_t(h.section_count) * h.entry_size; ++pos) {
        AlignedBytes flipped(bytes);
        flipped.data()[pos] ^= 0x01;
        emesh::View view;
        (void)emesh::open(flipped.data(), flipped.size, view);
        EXPECT_FALSE(emesh::validate(flipped.data(), flipped.size).empty()) << "byte " << pos;
    }
}

// tests/fuzz/seeds/emesh holds 1.2 files built here, so the fuzzers start from valid render
// sections: the split cube, and the rule mesh (every edge kind, FELD, SEED, META) split flat.
// INKFIN_WRITE_SEEDS=1 writes them again after an intended change.
TEST(RenderSections, TheFuzzSeedsAreTheseFilesAndValid) {
    format_test::RuleMesh rule = format_test::rule_mesh();
    format_test::add_flat_render_split(rule);
    const struct {
        const char* name;
        std::vector<uint8_t> bytes;
    } seeds[] = {{"split_cube.emesh", format_test::split_cube_file()},
                 {"rule_mesh_render.emesh", format_test::write_rule_mesh(rule)}};
    for (const auto& seed : seeds) {
        const std::string path = std::string(INKFIN_TESTS_DIR) + "/fuzz/seeds/emesh/" + seed.name;
        if (std::getenv("INKFIN_WRITE_SEEDS"))
            std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(seed.bytes.data()), std::streamsize(seed.bytes.size()));
        const std::string stored = read_all(path);
        EXPECT_EQ(stored, std::string(seed.bytes.begin(), seed.bytes.end())) << path << " differs from what the test builds";
        EXPECT_LT(stored.size(), 65536u) << "scripts/fuzz.sh seeds only files under 64 KiB";
        const std::vector<emesh::Error> problems = validate_bytes(seed.bytes);
        EXPECT_TRUE(problems.empty()) << seed.name << "\n" << listing(problems);
        EXPECT_EQ(reinterpret_cast<const emesh::Header*>(seed.bytes.data())->minor, 2) << seed.name;
    }
}
