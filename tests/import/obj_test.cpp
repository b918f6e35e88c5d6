// obj_test.cpp — the OBJ importer on small inputs written by the tests.
#include <cmath>

#include "import_test_support.h"

namespace inkbake::testing {
namespace {

using Polygons = std::vector<std::vector<uint32_t>>;

const char* const kCube =
    "# a unit cube\n"
    "mtllib missing.mtl\n"
    "o cube\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "g sides\nusemtl red\ns 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

const Polygons kCubeQuads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

Imported import(const ScratchDir& dir, const std::string& text) {
    return import_bytes(import_obj, dir, "input.obj", text);
}

TEST(Obj, CubeGivesEightPositionsAndSixQuads) {
    ScratchDir dir;
    Imported r = import(dir, kCube);
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.positions.size(), 8u);
    EXPECT_EQ(polygons(r.soup), kCubeQuads);
    EXPECT_EQ(r.soup.positions[6].x, 1.0f);
    EXPECT_EQ(r.soup.positions[6].y, 1.0f);
    EXPECT_EQ(r.soup.positions[6].z, 1.0f);
    EXPECT_TRUE(r.soup.normals.empty());
    EXPECT_TRUE(r.soup.corner_normal.empty());
    EXPECT_TRUE(r.soup.warnings.empty());  // a missing .mtl is fine
}

TEST(Obj, AllFourCornerFormsWithNormalsWhereGiven) {
    ScratchDir dir;
    Imported r = import(dir,
                        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                        "vt 0 0\nvt 1 0\nvt 1 1\n"
                        "vn 0 0 1\nvn 0 0 -1\n"
                        "f 1 2/1 3//2 4/3/1\n"
                        "f 1/1 2/2 3/3\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2, 3}, {0, 1, 2}}));
    ASSERT_EQ(r.soup.normals.size(), 2u);
    EXPECT_EQ(r.soup.normals[1].z, -1.0f);
    EXPECT_EQ(r.soup.corner_normal,
              (std::vector<uint32_t>{kNoNormal, kNoNormal, 1, 0, kNoNormal, kNoNormal, kNoNormal}));
}

TEST(Obj, NegativeIndicesCountBackFromTheLastVertexReadSoFar) {
    ScratchDir dir;
    Imported r = import(dir,
                        "v 0 0 0\nv 1 0 0\nv 1 1 0\n"
                        "f -3 -2 -1\n"
                        "v 0 1 0\nvn 0 0 1\n"
                        "f -4 -2//-1 -1\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2}, {0, 2, 3}}));
    EXPECT_EQ(r.soup.corner_normal,
              (std::vector<uint32_t>{kNoNormal, kNoNormal, kNoNormal, kNoNormal, 0, kNoNormal}));
}

TEST(Obj, FacesMayNameVerticesThatComeLater) {
    ScratchDir dir;
    Imported r = import(dir, "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2}}));
}

TEST(Obj, BackslashContinuesALine) {
    ScratchDir dir;
    Imported r = import(dir,
                        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv \\\n 0 1 0\n"
                        "f 1 2 \\\n3 \\  \n 4\n"
                        "f 1 2 9\n");
    ASSERT_TRUE(r.error);
    // The fourth vertex spans lines 4-5 and the quad 6-8, so the bad face is on line 9.
    EXPECT_EQ(r.error.message, "line 9: face index 9 out of range (4 vertices)");
    r = import(dir, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv \\\n 0 1 0\nf 1 2 \\\n3 \\  \n 4\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.positions.size(), 4u);
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2, 3}}));
}

TEST(Obj, LineEndingsLfCrLfLoneCrAndNoFinalNewlineGiveTheSameSoup) {
    ScratchDir dir;
    const std::string lf = kCube;
    std::string crlf, cr;
    for (char c : lf) {
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        cr += c == '\n' ? '\r' : c;
    }
    for (const std::string& text :
         {lf, crlf, cr, lf.substr(0, lf.size() - 1), crlf.substr(0, crlf.size() - 2)}) {
        Imported r = import(dir, text);
        ASSERT_FALSE(r.error) << r.error.message;
        EXPECT_EQ(r.soup.positions.size(), 8u);
        EXPECT_EQ(polygons(r.soup), kCubeQuads);
    }
    Imported r = import(dir, std::string("v 0 0 0\r\rv 1 0 0\r\r\nf 1 2 7\r"));
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.message, "line 5: face index 7 out of range (2 vertices)");
}

TEST(Obj, ByteOrderMarksAndUtf16AreDecoded) {
    ScratchDir dir;
    for (const std::string& text :
         {std::string("\xEF\xBB\xBF") + kCube, utf16(kCube, false), utf16(kCube, true)}) {
        Imported r = import(dir, text);
        ASSERT_FALSE(r.error) << r.error.message;
        EXPECT_EQ(r.soup.positions.size(), 8u);
        EXPECT_EQ(polygons(r.soup), kCubeQuads);
    }
    Imported r = import(dir, utf16("v 1 2 3\n", false) + "x");
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.message, "UTF-16 text has an odd number of bytes (19)");
}

TEST(Obj, NumberFormats) {
    ScratchDir dir;
    Imported r = import(dir,
                        "v .5 1. 1e-05\n"
                        "v 1E+2 +3 -0\n"
                        "v nan inf -inf\n"
                        "v +inf -NaN 1.#INF\n"
                        "v -1.#IND 1.#QNAN0 -1.#INF00\n"
                        "v 1e60 -1e60 1e-60\n"
                        "v 0.0000001e400 100e-400 12345678901234567890123456789012345678901\n");
    ASSERT_FALSE(r.error) << r.error.message;
    const auto& p = r.soup.positions;
    ASSERT_EQ(p.size(), 7u);
    EXPECT_EQ(p[0].x, 0.5f);
    EXPECT_EQ(p[0].y, 1.0f);
    EXPECT_EQ(p[0].z, 1e-05f);
    EXPECT_EQ(p[1].x, 100.0f);
    EXPECT_EQ(p[1].y, 3.0f);
    EXPECT_EQ(p[1].z, 0.0f);
    EXPECT_TRUE(std::signbit(p[1].z));
    EXPECT_TRUE(std::isnan(p[2].x));
    EXPECT_EQ(p[2].y, INFINITY);
    EXPECT_EQ(p[2].z, -INFINITY);
    EXPECT_EQ(p[3].x, INFINITY);
    EXPECT_TRUE(std::isnan(p[3].y));
    EXPECT_EQ(p[3].z, INFINITY);
    EXPECT_TRUE(std::isnan(p[4].x));
    EXPECT_TRUE(std::isnan(p[4].y));
    EXPECT_EQ(p[4].z, -INFINITY);
    // Beyond float's range: rounded like strtof does (to infinity or to zero).
    EXPECT_EQ(p[5].x, INFINITY);
    EXPECT_EQ(p[5].y, -INFINITY);
    EXPECT_EQ(p[5].z, 0.0f);
    EXPECT_EQ(p[6].x, INFINITY);
    EXPECT_EQ(p[6].y, 0.0f);
    EXPECT_EQ(p[6].z, INFINITY);
}

TEST(Obj, MalformedNumbersAreErrorsWithTheirLine) {
    ScratchDir dir;
    struct Case {
        const char* text;
        const char* message;
    };
    const Case cases[] = {
        {"v 1 2 3\nv 1 2 3.1+e2\n", "line 2: bad number '3.1+e2' in 'v'"},
        {"v 1 2\n", "line 1: 'v' needs 3 numbers"},
        {"\n\nvn 1 x 2\n", "line 3: bad number 'x' in 'vn'"},
        {"v 0x10 0 0\n", "line 1: bad number '0x10' in 'v'"},
        {"v +-1 0 0\n", "line 1: bad number '+-1' in 'v'"},
        {"v 1 2 3\nf 1 a 1\n", "line 2: bad face index 'a'"},
        {"v 1 2 3\nf 1/1/1/1 1 1\n", "line 2: bad face corner '1/1/1/1'"},
        {"v 1 2 3\nf /1 1 1\n", "line 2: bad face index ''"},
    };
    for (const Case& c : cases) {
        Imported r = import(dir, c.text);
        ASSERT_TRUE(r.error) << c.text;
        EXPECT_EQ(r.error.kind, ImportError::invalid);
        EXPECT_EQ(r.error.message, c.message);
    }
}

TEST(Obj, BadIndicesAreErrorsWithTheirLine) {
    ScratchDir dir;
    std::string eight_vertices;
    for (int i = 0; i < 8; ++i) eight_vertices += "v 0 0 " + std::to_string(i) + "\n";
    struct Case {
        std::string text;
        const char* message;
    };
    const Case cases[] = {
        {eight_vertices + "f 1 2 3\n\n\nf 1 2 9\n",
         "line 12: face index 9 out of range (8 vertices)"},
        {eight_vertices + "f 0 1 2\n", "line 9: face index 0 (OBJ indices start at 1)"},
        {eight_vertices + "f 1 2 -9\n", "line 9: face index -9 out of range (8 vertices so far)"},
        {"v 0 0 0\nf 1 1 -2\nv 1 1 1\n", "line 2: face index -2 out of range (1 vertices so far)"},
        {eight_vertices + "f 1 2 99999999999999999999\n",
         "line 9: bad face index '99999999999999999999'"},
        {eight_vertices + "f 1 2 4294967296\n", "line 9: face index 4294967296 out of range"},
        {eight_vertices + "vn 0 0 1\nf 1//0 2 3\n",
         "line 10: normal index 0 (OBJ indices start at 1)"},
    };
    for (const Case& c : cases) {
        Imported r = import(dir, c.text);
        ASSERT_TRUE(r.error) << c.text;
        EXPECT_EQ(r.error.message, c.message);
    }
}

// Normals are optional, and files whose `vn` lines were stripped while the faces still name
// them are common (OpenSubdiv's catmark_torus_creases0.obj): keep the surface, drop normals.
TEST(Obj, NormalIndicesThatPointNowhereDropTheNormalsWithAWarning) {
    ScratchDir dir;
    Imported r = import(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2}}));
    EXPECT_TRUE(r.soup.normals.empty());
    EXPECT_TRUE(r.soup.corner_normal.empty());
    EXPECT_EQ(r.soup.warnings,
              (std::vector<std::string>{"line 5: normal index 2 out of range (1 normals): "
                                        "ignored the file's normals"}));
    r = import(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//-1 2 3\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.warnings,
              (std::vector<std::string>{"line 4: normal index -1 out of range (0 normals so far): "
                                        "ignored the file's normals"}));
}

TEST(Obj, PointsAndLinesAreSkippedWithOneWarningPerKind) {
    ScratchDir dir;
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\n";
    for (int i = 0; i < 6; ++i) text += "l 1 2 3\n";
    for (int i = 0; i < 3; ++i) text += "p 1\n";
    text += "f 1 2 3\nf 1 2\nf 4\n";
    Imported r = import(dir, text);
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2}}));
    EXPECT_EQ(r.soup.warnings, (std::vector<std::string>{
                                   "skipped 6 line elements ('l')",
                                   "skipped 3 point elements ('p')",
                                   "skipped 2 faces with fewer than 3 corners ('f')",
                               }));
}

TEST(Obj, ExtrasAreIgnoredAndUnknownStatementsWarnedOnce) {
    ScratchDir dir;
    Imported r = import(dir,
                        "v 0 0 0 1 0.5 0.25\n"  // vertex colors
                        "v 1 0 0 1\n"           // w
                        "v 0 1 0 # comment\n"
                        "vt 0.5 0.5\nvp 0.1\n"
                        "cstype bspline\ncurv 0 1 1 2\n"
                        "f 1 2 3 # trailing comment\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.positions.size(), 3u);
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2}}));
    EXPECT_EQ(r.soup.warnings,
              (std::vector<std::string>{"ignored 2 statements of unknown or unsupported kinds "
                                        "(first: 'cstype' on line 6)"}));
}

TEST(Obj, AFileWithoutFacesIsNotAnImporterError) {
    ScratchDir dir;
    Imported r = import(dir, "");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.polygon_count(), 0u);
    r = import(dir, "# only a comment\nv 1 2 3\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.positions.size(), 1u);
}

TEST(Obj, BinaryBytesAreNotText) {
    ScratchDir dir;
    Imported r = import(dir, std::string("v 1 2 3\n\0\0\0", 11));
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.message, "not a text file (NUL byte at offset 8)");
}

TEST(Obj, ImportsAppendAndAFailedImportLeavesTheSoupAsItWas) {
    ScratchDir dir;
    PolygonSoup soup;
    ASSERT_FALSE(import_obj(dir.write("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), soup));
    ASSERT_FALSE(import_obj(
        dir.write("b.obj", "v 0 0 1\nv 1 0 1\nv 0 1 1\nvn 0 0 1\nf 1//1 2//1 3//1\n"), soup));
    EXPECT_EQ(polygons(soup), (Polygons{{0, 1, 2}, {3, 4, 5}}));
    EXPECT_EQ(soup.corner_normal,
              (std::vector<uint32_t>{kNoNormal, kNoNormal, kNoNormal, 0, 0, 0}));
    const PolygonSoup before = soup;
    ImportError error = import_obj(
        dir.write("c.obj", "v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\nl 1 2\nf 1 2 4\n"), soup);
    ASSERT_TRUE(error);
    EXPECT_EQ(soup.positions.size(), before.positions.size());
    EXPECT_EQ(soup.face_offsets, before.face_offsets);
    EXPECT_EQ(soup.corner_position, before.corner_position);
    EXPECT_EQ(soup.corner_normal, before.corner_normal);
    EXPECT_EQ(soup.warnings, before.warnings);
}

TEST(Obj, MissingFilesAndFoldersAreIoErrors) {
    ScratchDir dir;
    PolygonSoup soup;
    ImportError error = import_obj(dir.path("absent.obj"), soup);
    EXPECT_EQ(error.kind, ImportError::io);
    EXPECT_EQ(error.message, "cannot open: No such file or directory");
    error = import_obj(dir.path(""), soup);
    EXPECT_EQ(error.kind, ImportError::io);
    EXPECT_EQ(error.message, "cannot read: Is a directory");
}

}  // namespace
}  // namespace inkbake::testing
