// stl_test.cpp — the STL importer, ASCII and binary.
#include <cstring>

#include "import_test_support.h"

namespace inkbake::testing {
namespace {

using Polygons = std::vector<std::vector<uint32_t>>;

Imported import(const ScratchDir& dir, const std::string& bytes) {
    return import_bytes(import_stl, dir, "input.stl", bytes);
}

void append_u32(std::string& out, uint32_t v) {
    for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
}

void append_f32(std::string& out, float f) {
    uint32_t bits;
    std::memcpy(&bits, &f, 4);
    append_u32(out, bits);
}

// A binary STL of `count` triangles; triangle t has corners (t, 0, 0), (t, 1, 0), (t, 0, 1).
std::string binary_stl(uint32_t count, const std::string& header_text = "binary test") {
    std::string out = header_text;
    out.resize(80, '\0');
    append_u32(out, count);
    for (uint32_t t = 0; t < count; ++t) {
        for (float n : {0.0f, 0.0f, 1.0f}) append_f32(out, n);
        const float corners[3][3] = {{float(t), 0, 0}, {float(t), 1, 0}, {float(t), 0, 1}};
        for (const auto& corner : corners) {
            for (float c : corner) append_f32(out, c);
        }
        out += std::string("\x12\x34", 2);  // attribute bytes, unused
    }
    return out;
}

void expect_triangles(const Imported& r, uint32_t count) {
    ASSERT_FALSE(r.error) << r.error.message;
    ASSERT_EQ(r.soup.positions.size(), 3u * count);
    ASSERT_EQ(r.soup.polygon_count(), count);
    for (uint32_t t = 0; t < count; ++t) {
        EXPECT_EQ(polygons(r.soup)[t], (std::vector<uint32_t>{3 * t, 3 * t + 1, 3 * t + 2}));
        EXPECT_EQ(r.soup.positions[3 * t + 1].x, float(t));
        EXPECT_EQ(r.soup.positions[3 * t + 1].y, 1.0f);
        EXPECT_EQ(r.soup.positions[3 * t + 2].z, 1.0f);
    }
    EXPECT_TRUE(r.soup.normals.empty());  // facet normals are not vertex normals
    EXPECT_TRUE(r.soup.corner_normal.empty());
}

TEST(Stl, AsciiFacetsGiveThreeNewPositionsEach) {
    ScratchDir dir;
    Imported r = import(dir,
                        "solid two triangles\n"
                        "  facet normal 0 0 1\n    outer loop\n"
                        "      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n"
                        "    endloop\n  endfacet\n"
                        "  facet normal 0 0 1\n    outer loop\n"
                        "      vertex 1 0 0\n      vertex 1 1 0\n      vertex 0 1 0\n"
                        "    endloop\n  endfacet\n"
                        "endsolid two triangles\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.positions.size(), 6u);
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2}, {3, 4, 5}}));
    EXPECT_EQ(coordinates(r.soup.positions)[4], (std::vector<float>{1, 1, 0}));
    EXPECT_TRUE(r.soup.corner_normal.empty());
    EXPECT_TRUE(r.soup.warnings.empty());
}

TEST(Stl, AsciiInCapitalsWithCrLfSeveralSolidsAndNoFinalEndsolid) {
    ScratchDir dir;
    const std::string facet =
        "FACET NORMAL 0.0E+00 0.0E+00 -1.0E+00\r\nOUTER LOOP\r\nVERTEX 1.5E+00 0 0\r\n"
        "VERTEX 0 1 0\r\nVERTEX 0 0 1\r\nENDLOOP\r\nENDFACET\r\n";
    Imported r = import(dir, "SOLID a\r\n" + facet + "ENDSOLID a\r\nsolid b\r\n" + facet + facet);
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.polygon_count(), 3u);
    EXPECT_EQ(r.soup.positions[6].x, 1.5f);
    EXPECT_EQ(r.soup.warnings, (std::vector<std::string>{"the file ends without 'endsolid'"}));
}

TEST(Stl, AsciiLoopsOfOtherSizes) {
    ScratchDir dir;
    Imported r = import(dir,
                        "solid\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                        "vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\n"
                        "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"
                        "endfacet\nendsolid\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2, 3}}));
    EXPECT_EQ(r.soup.warnings,
              (std::vector<std::string>{"skipped 1 facets with fewer than 3 vertices"}));
}

TEST(Stl, AsciiErrorsNameTheLine) {
    ScratchDir dir;
    struct Case {
        std::string text;
        const char* message;
    };
    const std::string start = "solid x\nfacet normal 0 0 1\nouter loop\n";
    const Case cases[] = {
        {start + "vertex 0 0 0\nvertex 1 0 zero\n", "line 5: bad number 'zero' in 'vertex'"},
        {start + "vertex 0 0 0\nvertex 1 0\n", "line 5: file ends inside 'vertex'"},
        {start + "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nfacet\n",
         "line 9: file ends where 'normal' was expected"},
        {start + "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendfacet\n",
         "line 7: expected 'vertex' or 'endloop', got 'endfacet'"},
        {start + "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n",
         "line 7: file ends where 'endfacet' was expected"},
        {"solid x\nfacet normal 0 0 1\ninner loop\n", "line 3: expected 'outer', got 'inner'"},
        {"solid x\nvertex 1 2 3\n", "line 2: expected 'facet' or 'endsolid', got 'vertex'"},
        {start, "line 3: file ends inside a facet"},
    };
    for (const Case& c : cases) {
        Imported r = import(dir, c.text);
        ASSERT_TRUE(r.error) << c.text;
        EXPECT_EQ(r.error.kind, ImportError::invalid);
        EXPECT_EQ(r.error.message, c.message);
    }
}

TEST(Stl, Binary) {
    ScratchDir dir;
    expect_triangles(import(dir, binary_stl(12)), 12);
    Imported empty = import(dir, binary_stl(0));
    ASSERT_FALSE(empty.error) << empty.error.message;
    EXPECT_EQ(empty.soup.polygon_count(), 0u);
}

// Many exporters start the 80-byte header of a binary file with "solid".
TEST(Stl, BinaryWhoseHeaderSaysSolidIsStillBinary) {
    ScratchDir dir;
    expect_triangles(import(dir, binary_stl(5, "solid cube exported by a CAD tool")), 5);
    // Even with the size off by trailing bytes, the floats are not text.
    Imported r = import(dir, binary_stl(5, "solid cube") + "junk");
    expect_triangles(r, 5);
    EXPECT_EQ(r.soup.warnings,
              (std::vector<std::string>{"ignored 4 bytes after the last of 5 triangles"}));
    // A header padded with spaces, not NULs: still binary by its size.
    std::string spaced = binary_stl(3, "solid");
    for (size_t i = 5; i < 80; ++i) spaced[i] = ' ';
    expect_triangles(import(dir, spaced), 3);
}

TEST(Stl, TruncatedBinaryAtEveryLengthFailsCleanly) {
    ScratchDir dir;
    for (const char* header : {"binary", "solid binary"}) {
        const std::string bytes = binary_stl(4, header);
        for (size_t length = 0; length < bytes.size(); ++length) {
            const std::string cut = bytes.substr(0, length);
            Imported r = import(dir, cut);
            EXPECT_EQ(r.soup.polygon_count(), 0u);
            // Cut inside the header text, "solid binary" is an ASCII STL without facets.
            if (cut.find('\0') == std::string::npos && !r.error) continue;
            ASSERT_TRUE(r.error) << header << " cut at " << length;
            EXPECT_EQ(r.error.kind, ImportError::invalid);
        }
    }
    Imported r = import(dir, binary_stl(4).substr(0, 200));
    EXPECT_EQ(r.error.message, "binary STL with 4 triangles needs 284 bytes, file has 200");
    r = import(dir, "hello");
    EXPECT_EQ(r.error.message,
              "not an STL file: 5 bytes, neither ASCII ('solid ...') nor a binary header "
              "(84 bytes)");
}

TEST(Stl, HugeBinaryCountIsRefusedWithoutAllocating) {
    ScratchDir dir;
    std::string bytes = binary_stl(1);
    bytes[80] = bytes[81] = bytes[82] = bytes[83] = '\xFF';
    Imported r = import(dir, bytes);
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.message,
              "binary STL with 4294967295 triangles needs 214748364834 bytes, "
              "file has 134");
}

}  // namespace
}  // namespace inkbake::testing
