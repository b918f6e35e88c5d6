// off_test.cpp — the OFF importer on small inputs written by the tests.
#include "import_test_support.h"

namespace inkbake::testing {
namespace {

using Polygons = std::vector<std::vector<uint32_t>>;

const char* const kCubeBody =
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
const Polygons kCubeQuads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

Imported import(const ScratchDir& dir, const std::string& text) {
    return import_bytes(import_off, dir, "input.off", text);
}

void expect_cube(const Imported& r) {
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.positions.size(), 8u);
    EXPECT_EQ(r.soup.positions[6].x, 1.0f);
    EXPECT_EQ(r.soup.positions[6].z, 1.0f);
    EXPECT_EQ(polygons(r.soup), kCubeQuads);
    EXPECT_TRUE(r.soup.warnings.empty());
}

TEST(Off, CubeWithCommentsAndBlankLines) {
    ScratchDir dir;
    expect_cube(import(dir, std::string("OFF\n# a cube\n\n8 6 12 # counts\n") + kCubeBody));
    expect_cube(import(dir, std::string("OFF 8 6 12\n") + kCubeBody));
    expect_cube(import(dir, std::string("OFF8 6 12\n") + kCubeBody));  // a known writer's bug
    expect_cube(import(dir, std::string("8 6 0\n") + kCubeBody));      // the keyword is optional
    Imported r = import(dir, std::string("OFF\r\n8 6 12\r\n") + kCubeBody);
    expect_cube(r);
    EXPECT_TRUE(r.soup.normals.empty());
    EXPECT_TRUE(r.soup.corner_normal.empty());
}

TEST(Off, NormalsAndColors) {
    ScratchDir dir;
    const char* const triangle_faces = "3 0 1 2\n3 2 1 0 255 0 0\n";
    Imported r = import(
        dir, std::string("NOFF\n3 2 0\n0 0 0 0 0 1\n1 0 0 0 1 0\n0 1 0 1 0 0\n") + triangle_faces);
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(coordinates(r.soup.normals),
              (std::vector<std::vector<float>>{{0, 0, 1}, {0, 1, 0}, {1, 0, 0}}));
    EXPECT_EQ(r.soup.corner_normal, (std::vector<uint32_t>{0, 1, 2, 2, 1, 0}));

    for (const char* header : {"COFF\n3 2 0\n", "CNOFF\n3 2 0\n"}) {
        const bool normals = header[1] == 'N';
        std::string text = header;
        text += normals ? "0 0 0 0 0 1 255 0 0 255\n1 0 0 0 0 1 0.5 0.5 0.5\n0 1 0 0 0 1 1 1 1 1\n"
                        : "0 0 0 255 0 0 255\n1 0 0 0.5 0.5 0.5\n0 1 0 1 1 1 1\n";
        r = import(dir, text + triangle_faces);
        ASSERT_FALSE(r.error) << r.error.message;
        EXPECT_EQ(coordinates(r.soup.positions),
                  (std::vector<std::vector<float>>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
        EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2}, {2, 1, 0}}));
        EXPECT_EQ(r.soup.normals.size(), normals ? 3u : 0u);
    }
}

TEST(Off, PolygonsOfAnySizeAndShortOnesSkipped) {
    ScratchDir dir;
    Imported r = import(dir,
                        "OFF\n6 5 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n0 0 1\n"
                        "5 0 1 2 3 4\n3 0 1 5\n6 0 1 2 3 4 5\n2 0 1\n0\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2, 3, 4}, {0, 1, 5}, {0, 1, 2, 3, 4, 5}}));
    EXPECT_EQ(r.soup.warnings,
              (std::vector<std::string>{"skipped 2 faces with fewer than 3 corners"}));
}

TEST(Off, ErrorsNameTheLine) {
    ScratchDir dir;
    struct Case {
        std::string text;
        const char* message;
    };
    const Case cases[] = {
        {"", "empty OFF file"},
        {"OFF\n", "OFF file ends before its counts"},
        {"OFF\n8\n", "line 2: needs vertex and face counts ('8 6 12')"},
        {"OFF\n-1 0 0\n", "line 2: bad vertex count '-1'"},
        {"OFF\n3 x 0\n", "line 2: bad face count 'x'"},
        {"OFF BINARY\n3 1 0\n", "line 1: binary OFF is not supported"},
        {"4OFF\n3 1 0\n", "line 1: '4OFF': only three-dimensional OFF is supported"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n# a comment long enough to pass the count check\n",
         "file ends after 2 of 3 vertices"},
        {"OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "line 4: vertex 1 needs 3 numbers, has 2"},
        {"NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0\n0 1 0 0 0 1\n3 0 1 2\n",
         "line 4: vertex 1 needs 6 numbers, has 3"},
        {"OFF\n3 1 0\n0 0 0\n1 0 O\n0 1 0\n3 0 1 2\n", "line 4: bad number 'O' in vertex 1"},
        {"OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "file ends after 1 of 2 faces"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n\n# c\n3 0 1 3\n",
         "line 8: face 0: vertex index 3 out of range (3 vertices)"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
         "line 6: face 0: vertex index -1 out of range (3 vertices)"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "line 6: face 0 has 3 of 4 indices"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\nx 0 1 2\n", "line 6: face 0: bad corner count 'x'"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n", "line 6: face 0: bad vertex index '2.5'"},
        {std::string("OFF\n3 1 0\n0 0 0\0\n", 16), "not a text file (NUL byte at offset 15)"},
    };
    for (const Case& c : cases) {
        Imported r = import(dir, c.text);
        ASSERT_TRUE(r.error) << c.text;
        EXPECT_EQ(r.error.kind, ImportError::invalid);
        EXPECT_EQ(r.error.message, c.message);
    }
}

TEST(Off, CountsBeyondTheFileAreRefusedBeforeAnythingIsReserved) {
    ScratchDir dir;
    const std::string text = "OFF\n4000000000 1 0\n0 0 0\n";
    Imported r = import(dir, text);
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.message,
              "line 2: vertex count 4000000000 and face count 1 need more bytes than the 6 left "
              "in the file (" +
                  std::to_string(text.size()) + " bytes)");
    r = import(dir, "OFF\n3 4611686018427387903 0\n0 0 0\n1 0 0\n0 1 0\n");
    ASSERT_TRUE(r.error);
    EXPECT_NE(r.error.message.find("face count 4611686018427387903 need more bytes"),
              std::string::npos);
}

TEST(Off, TruncationNeverCrashes) {
    ScratchDir dir;
    const std::string bytes = std::string("OFF\n8 6 12\n") + kCubeBody;
    for (size_t length = 0; length < bytes.size(); ++length) {
        Imported r = import(dir, bytes.substr(0, length));
        if (!r.error) {
            EXPECT_EQ(r.soup.polygon_count(), 6u) << "cut at " << length;
        }
    }
}

}  // namespace
}  // namespace inkbake::testing
