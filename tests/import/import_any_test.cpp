// import_any_test.cpp — picking the importer by extension and by content.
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

std::string binary_stl_one_triangle() {
    std::string bytes(84 + 50, '\0');
    bytes[80] = 1;
    return bytes;
}

Imported import(const ScratchDir& dir, const std::string& name, const std::string& bytes) {
    return import_bytes(import_any, dir, name, bytes);
}

TEST(ImportAny, PicksByExtensionIgnoringCase) {
    ScratchDir dir;
    const std::pair<const char*, const char*> files[] = {
        {"a.obj", kObj}, {"b.OBJ", kObj}, {"c.off", kOff}, {"d.Off", kOff},
        {"e.ply", kPly}, {"f.PLY", kPly}, {"g.stl", kStl}, {"h.StL", kStl},
    };
    for (const auto& [name, content] : files) {
        Imported r = import(dir, name, content);
        ASSERT_FALSE(r.error) << name << ": " << r.error.message;
        EXPECT_EQ(r.soup.polygon_count(), 1u) << name;
    }
    // The extension decides, whatever the content says.
    Imported r = import(dir, "ply_text.obj", kPly);
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.polygon_count(), 0u);
    ASSERT_EQ(r.soup.warnings.size(), 1u);
    EXPECT_EQ(r.soup.warnings[0].find("(first: 'ply' on line 1)") == std::string::npos, false)
        << "the OBJ importer read it: " << r.soup.warnings[0];
}

TEST(ImportAny, SniffsTheContentWhenTheExtensionIsUnknown) {
    ScratchDir dir;
    const std::pair<const char*, std::string> files[] = {
        {"mesh", kObj},
        {"mesh.txt", kOff},
        {"mesh.dat", kPly},
        {"mesh.bin", kStl},
        {"a.b/mesh", kObj},
        {"binary_stl", binary_stl_one_triangle()},
        {"utf16", utf16(kObj, true)},
    };
    for (const auto& [name, content] : files) {
        Imported r = import(dir, name, content);
        ASSERT_FALSE(r.error) << name << ": " << r.error.message;
        EXPECT_EQ(r.soup.polygon_count(), 1u) << name;
    }
}

TEST(ImportAny, GltfByExtensionOrMagicGoesToTheGltfImporter) {
    ScratchDir dir;
    for (const auto& [name, content] : {std::pair<const char*, const char*>{"x.gltf", "{}"},
                                        {"x.GLB", "glTF"},
                                        {"x.unknown", "glTF\x02\0\0\0"},
                                        {"y.unknown", "  {\"asset\": {}}"}}) {
        Imported r = import(dir, name, content);
        // Whatever import_gltf says about these, it was asked: the dispatcher did not give up.
        EXPECT_NE(r.error.message, "unrecognised file format") << name;
    }
}

TEST(ImportAny, UnknownFormatsAndMissingFiles) {
    ScratchDir dir;
    for (const std::string& content :
         {std::string(""), std::string("hello world\n"), std::string("\x89PNG\r\n\x1a\n", 8)}) {
        Imported r = import(dir, "mystery", content);
        EXPECT_EQ(r.error.kind, ImportError::invalid);
        EXPECT_EQ(r.error.message, "unrecognised file format");
    }
    PolygonSoup soup;
    ImportError error = import_any(dir.path("absent"), soup);
    EXPECT_EQ(error.kind, ImportError::io);
    EXPECT_EQ(error.message, "cannot open: No such file or directory");
    error = import_any(dir.path("absent.obj"), soup);
    EXPECT_EQ(error.kind, ImportError::io);
}

}  // namespace
}  // namespace inkbake::testing
