// import_any_test.cpp — which importer a file goes to: its content's signature first, its
// extension only when the content carries none (README.md, "Bake", has the rule).
#include <cstring>

#include "format_sniff.h"
#include "import_test_support.h"

namespace inkbake::testing {
namespace {

const char* const kObj = "# triangle\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const char* const kOff = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
const char* const kPly =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
const char* const kStl =
    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
    "endloop\nendfacet\nendsolid t\n";

void put_f32(std::string& bytes, size_t at, float value) {
    std::memcpy(&bytes[at], &value, 4);  // the test machines are little-endian, as STL is
}

// One triangle (1,2,3) (4,5,6) (7,8,9) in a binary STL whose 80-byte header is `header`.
std::string binary_stl(const std::string& header = "") {
    std::string bytes(84 + 50, '\0');
    bytes.replace(0, header.size(), header);
    bytes[80] = 1;
    for (int i = 0; i < 9; ++i) put_f32(bytes, 84 + 12 + 4 * i, float(i + 1));
    return bytes;
}

Imported import(const ScratchDir& dir, const std::string& name, const std::string& bytes) {
    return import_bytes(import_any, dir, name, bytes);
}

TEST(ImportAny, ReadsEveryFormatByItsNameIgnoringCase) {
    ScratchDir dir;
    const std::pair<const char*, std::string> files[] = {
        {"a.obj", kObj}, {"b.OBJ", kObj}, {"c.off", kOff}, {"d.Off", kOff},
        {"e.ply", kPly}, {"f.PLY", kPly}, {"g.stl", kStl}, {"h.StL", binary_stl()},
    };
    for (const auto& [name, content] : files) {
        Imported r = import(dir, name, content);
        ASSERT_FALSE(r.error) << name << ": " << r.error.message;
        EXPECT_EQ(r.soup.polygon_count(), 1u) << name;
    }
}

// The user's case: today an OBJ renamed .stl was read as a binary STL of 942681648 triangles.
TEST(ImportAny, TheContentDecidesOverTheExtension) {
    ScratchDir dir;
    const std::pair<const char*, std::string> files[] = {
        {"obj.stl", kObj},         {"obj.glb", kObj},  {"obj.ply", kObj}, {"off.ply", kOff},
        {"ply.obj", kPly},         {"ply.off", kPly},  {"stl.obj", kStl}, {"stl.gltf", kStl},
        {"binary.obj", binary_stl()}, {"binary.ply", binary_stl("solid in the header")},
    };
    for (const auto& [name, content] : files) {
        Imported r = import(dir, name, content);
        ASSERT_FALSE(r.error) << name << ": " << r.error.message;
        EXPECT_EQ(r.soup.polygon_count(), 1u) << name;
        EXPECT_TRUE(r.soup.warnings.empty()) << name << ": " << r.soup.warnings[0];
    }
    // The OBJ importer would have read the PLY with a warning per line and no polygon: the
    // positions prove the PLY importer read it.
    Imported r = import(dir, "ply_text.obj", kPly);
    EXPECT_EQ(coordinates(r.soup.positions),
              (std::vector<std::vector<float>>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
}

// Many exporters start the free 80-byte header of a binary STL with "solid": the exact size
// 84 + 50 x count still makes it binary, under any name.
TEST(ImportAny, BinaryStlWhoseHeaderStartsWithSolidStaysBinary) {
    ScratchDir dir;
    const std::string bytes = binary_stl("solid cube exported by a CAD program");
    for (const char* name : {"cube.stl", "cube", "cube.obj", "cube.bin"}) {
        Imported r = import(dir, name, bytes);
        ASSERT_FALSE(r.error) << name << ": " << r.error.message;
        EXPECT_EQ(coordinates(r.soup.positions),
                  (std::vector<std::vector<float>>{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}))
            << name;
    }
    EXPECT_EQ(format_from_content(bytes, bytes.size()), InputFormat::stl);
    // One byte more and it is no longer binary STL by its size; named .stl it goes to the STL
    // importer, which reads it as binary with a warning about the extra byte.
    Imported r = import(dir, "longer.stl", bytes + std::string(1, '\0'));
    ASSERT_FALSE(r.error) << r.error.message;
    ASSERT_EQ(r.soup.warnings.size(), 1u);
    EXPECT_EQ(r.soup.warnings[0], "ignored 1 bytes after the last of 1 triangles");
}

TEST(ImportAny, SniffsEveryFormatWithoutAnExtension) {
    ScratchDir dir;
    const std::pair<const char*, std::string> files[] = {
        {"mesh", kObj},
        {"mesh.txt", kOff},
        {"mesh.dat", kPly},
        {"mesh.bin", kStl},
        {"a.b/mesh", kObj},
        {"binary_stl", binary_stl()},
        {"utf16", utf16(kObj, true)},
        {"utf16le", utf16(kObj, false)},
        {"crlf", "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
                 "property float z\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\n"
                 "end_header\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n"},
        {"coff", "COFF\n3 1 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2\n"},
        {"stoff", "# comment first\nSTOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n"},
        {"bom_obj", std::string("\xEF\xBB\xBF") + kObj},
        {"upper_stl", "SOLID T\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\n"
                      "VERTEX 0 1 0\nENDLOOP\nENDFACET\nENDSOLID T\n"},
    };
    for (const auto& [name, content] : files) {
        Imported r = import(dir, name, content);
        ASSERT_FALSE(r.error) << name << ": " << r.error.message;
        EXPECT_EQ(r.soup.polygon_count(), 1u) << name;
    }
}

TEST(ImportAny, SignaturesAreTheDocumentedOnes) {
    const std::pair<std::string, InputFormat> heads[] = {
        {"glTF\x02", InputFormat::glb},
        {" \n\t{\"asset\":{}}", InputFormat::gltf_json},
        {"\xEF\xBB\xBF{}", InputFormat::gltf_json},
        {"ply\n", InputFormat::ply},
        {"ply\r\n", InputFormat::ply},
        {"ply format", InputFormat::unknown},   // no line break after "ply"
        {"plyx\n", InputFormat::unknown},
        {"OFF\n", InputFormat::off},
        {"NOFF\n", InputFormat::off},
        {"STCNOFF\n", InputFormat::off},
        {"OFF8 6 0\n", InputFormat::off},       // a count glued to the keyword
        {"XOFF\n", InputFormat::unknown},
        {"OFFSET 1\n", InputFormat::unknown},
        {"solid x\nfacet normal", InputFormat::stl},
        {"solid x\nendsolid x\n", InputFormat::stl},
        {"solid x\n", InputFormat::unknown},    // no facet: could be anything named solid
        {"solidity\n", InputFormat::unknown},
        {"vn 0 0 1\n", InputFormat::obj},
        {"# only\n# comments\n", InputFormat::unknown},
        {"\n\ng group\n", InputFormat::obj},
        {"mtllib a.mtl\n", InputFormat::obj},
        {"vertex 0 0 0\n", InputFormat::unknown},
        {std::string("v 0 0 0\n\0", 9), InputFormat::unknown},  // a NUL byte: not text
        {"v 0 0 0\x01\n", InputFormat::unknown},                // a control byte: not text
    };
    for (const auto& [head, format] : heads) {
        EXPECT_EQ(format_from_content(head, head.size()), format) << head;
    }
    // Binary STL by its size only: 84 + 50 x count, to the byte.
    std::string header(84, '\0');
    header[80] = 2;
    EXPECT_EQ(format_from_content(header, 184), InputFormat::stl);
    EXPECT_EQ(format_from_content(header, 183), InputFormat::unknown);
    EXPECT_EQ(format_from_content(header, 185), InputFormat::unknown);
    header[80] = 0;
    EXPECT_EQ(format_from_content(header, 84), InputFormat::stl);  // 0 triangles: its importer says so
}

// No signature: the name decides when the content could be of that format, and the format's
// importer says what is wrong; otherwise the message says what the name's format needs.
TEST(ImportAny, TheExtensionBreaksATie) {
    ScratchDir dir;
    // An OFF without its optional keyword has no signature; named .off it is read.
    const char* const headerless_off = "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    Imported r = import(dir, "no_keyword.off", headerless_off);
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.polygon_count(), 1u);
    r = import(dir, "no_keyword", headerless_off);
    EXPECT_EQ(r.error.kind, ImportError::invalid);
    EXPECT_EQ(r.error.message, unrecognised_format_message());

    // A binary STL cut short, its header starting with "solid": the STL importer explains.
    const std::string cut = binary_stl("solid part").substr(0, 120);
    r = import(dir, "cut.stl", cut);
    EXPECT_EQ(r.error.message, "binary STL with 1 triangles needs 134 bytes, file has 120");
    r = import(dir, "cut.obj", cut);
    EXPECT_EQ(r.error.message, "not an OBJ: binary data (an OBJ is text of v, f, ... lines)");

    // An OBJ whose only statements are ones the sniffer does not know is still read as an OBJ.
    r = import(dir, "curves.obj", "curv 0 1 1 2\n");
    ASSERT_FALSE(r.error) << r.error.message;

    // A small OBJ from an old DOS editor ends with 0x1A: still text, still an OBJ.
    r = import(dir, "dos", std::string(kObj) + "\x1A");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.polygon_count(), 1u);
    // Control bytes without a NUL are no text signature, but named .obj the OBJ reader is asked
    // (it refuses only NUL bytes itself).
    r = import(dir, "odd.obj", std::string(kObj) + "\x01\n");
    EXPECT_EQ(r.error.message.find("not an OBJ"), std::string::npos) << r.error.message;
    EXPECT_EQ(r.soup.polygon_count(), 1u);
}

TEST(ImportAny, ABadGlbMagicSaysSo) {
    ScratchDir dir;
    std::string glb = std::string("glTX\x02\0\0\0\x14\0\0\0", 12) + std::string("\x00\x00\x00\x00JSON", 8);
    Imported r = import(dir, "model.glb", glb);
    EXPECT_EQ(r.error.kind, ImportError::invalid);
    EXPECT_EQ(r.error.message, "not a GLB: bad magic \"glTX\" (a GLB starts with \"glTF\")");
    glb[0] = '\x89';
    r = import(dir, "model.GLB", glb);
    EXPECT_EQ(r.error.message, "not a GLB: bad magic \"\\x89lTX\" (a GLB starts with \"glTF\")");
    r = import(dir, "model.gltf", glb);
    EXPECT_EQ(r.error.message,
              "not a glTF: binary data without the GLB magic \"glTF\" (a .gltf is JSON text)");
    r = import(dir, "model", glb);
    EXPECT_EQ(r.error.message, unrecognised_format_message());
}

TEST(ImportAny, GltfByMagicOrBraceGoesToTheGltfImporter) {
    ScratchDir dir;
    for (const auto& [name, content] : {std::pair<const char*, const char*>{"x.gltf", "{}"},
                                        {"x.GLB", "glTF"},
                                        {"x.unknown", "glTF\x02\0\0\0"},
                                        {"y.unknown", "  {\"asset\": {}}"},
                                        {"z.stl", "{\"asset\": {}}"}}) {
        Imported r = import(dir, name, content);
        // Whatever import_gltf says about these, it was asked: its messages are about glTF.
        EXPECT_EQ(r.error.kind, ImportError::invalid) << name;
        EXPECT_EQ(r.error.message.find("unrecognised"), std::string::npos) << name << ": " << r.error.message;
        EXPECT_EQ(r.error.message.find("STL"), std::string::npos) << name << ": " << r.error.message;
    }
}

TEST(ImportAny, NoFormatNamesWhatWasLookedFor) {
    ScratchDir dir;
    for (const std::string& content :
         {std::string("hello world\n"), std::string("\x89PNG\r\n\x1a\n", 8)}) {
        Imported r = import(dir, "mystery", content);
        EXPECT_EQ(r.error.kind, ImportError::invalid);
        EXPECT_EQ(r.error.message, unrecognised_format_message());
    }
    EXPECT_NE(unrecognised_format_message().find("OBJ"), std::string::npos);
    EXPECT_NE(unrecognised_format_message().find("\"glTF\""), std::string::npos);

    const std::pair<const char*, const char*> named[] = {
        {"hello.stl", "not an STL: text that does not start with \"solid\" (ASCII STL), and its size "
                      "is not 84 + 50 x the triangle count at bytes 80..83 (binary STL)"},
        {"hello.ply", "not a PLY: it starts with \"hell\" (a PLY starts with \"ply\" and a line break)"},
        {"hello.glb", "not a GLB: bad magic \"hell\" (a GLB starts with \"glTF\")"},
    };
    for (const auto& [name, message] : named) {
        Imported r = import(dir, name, "hello world\n");
        EXPECT_EQ(r.error.kind, ImportError::invalid) << name;
        EXPECT_EQ(r.error.message, message) << name;
    }
    for (const char* name : {"empty", "empty.obj", "empty.glb", "empty.stl"}) {
        Imported r = import(dir, name, "");
        EXPECT_EQ(r.error.message, "the file is empty") << name;
    }
}

TEST(ImportAny, MissingFilesAreIoErrors) {
    ScratchDir dir;
    PolygonSoup soup;
    ImportError error = import_any(dir.path("absent"), soup);
    EXPECT_EQ(error.kind, ImportError::io);
    EXPECT_EQ(error.message, "cannot open: No such file or directory");
    error = import_any(dir.path("absent.obj"), soup);
    EXPECT_EQ(error.kind, ImportError::io);
}

}  // namespace
}  // namespace inkbake::testing
