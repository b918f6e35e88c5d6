// ply_test.cpp — the PLY importer on files built by the tests in all three encodings.
#include <cmath>
#include <cstring>
#include <map>

#include "import_test_support.h"

namespace inkbake::testing {
namespace {

using Polygons = std::vector<std::vector<uint32_t>>;

const char* const kEncodings[] = {"ascii", "binary_little_endian", "binary_big_endian"};

// Builds a PLY file from a header and a sequence of values, in any encoding, so one test body
// checks all three with the same content.
class PlyBuilder {
public:
    explicit PlyBuilder(std::string format) : format_(std::move(format)) {}

    PlyBuilder& line(const std::string& header_line) {
        header_ += header_line + "\n";
        return *this;
    }
    PlyBuilder& value(const std::string& type, double v) {
        if (ascii()) {
            if (!body_.empty() && body_.back() != '\n') body_ += ' ';
            char text[64];
            std::snprintf(text, sizeof text, "%.9g", v);
            body_ += text;
            return *this;
        }
        const auto size = kSizes.at(type);
        uint64_t bits = 0;
        if (type == "float" || type == "float32") {
            float f = static_cast<float>(v);
            uint32_t b;
            std::memcpy(&b, &f, 4);
            bits = b;
        } else if (type == "double" || type == "float64") {
            std::memcpy(&bits, &v, 8);
        } else {
            bits = static_cast<uint64_t>(static_cast<int64_t>(v));
        }
        for (size_t i = 0; i < size; ++i) {
            const size_t shift = big_endian() ? 8 * (size - 1 - i) : 8 * i;
            body_ += static_cast<char>((bits >> shift) & 0xFF);
        }
        return *this;
    }
    PlyBuilder& list(const std::string& count_type, const std::string& item_type,
                     const std::vector<double>& items) {
        value(count_type, static_cast<double>(items.size()));
        for (double item : items) value(item_type, item);
        return *this;
    }
    PlyBuilder& end_item() {
        if (ascii()) body_ += "\n";
        return *this;
    }
    std::string bytes(const std::string& newline = "\n") const {
        std::string header = "ply\nformat " + format_ + " 1.0\n" + header_ + "end_header\n";
        std::string out;
        for (char c : header) out += c == '\n' ? newline : std::string(1, c);
        return out + body_;
    }

private:
    bool ascii() const { return format_ == "ascii"; }
    bool big_endian() const { return format_ == "binary_big_endian"; }

    inline static const std::map<std::string, size_t> kSizes = {
        {"char", 1},   {"int8", 1},    {"uchar", 1},  {"uint8", 1},   {"short", 2}, {"int16", 2},
        {"ushort", 2}, {"uint16", 2},  {"int", 4},    {"int32", 4},   {"uint", 4},  {"uint32", 4},
        {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8},
    };
    std::string format_;
    std::string header_;
    std::string body_;
};

const float kCubeCorners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const Polygons kCubeQuads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

std::string cube(const std::string& format, const std::string& coordinate = "float",
                 const std::string& count = "uchar", const std::string& index = "int",
                 const std::string& list_name = "vertex_indices") {
    PlyBuilder ply(format);
    ply.line("comment made by ply_test").line("obj_info a cube").line("element vertex 8");
    for (const char* axis : {"x", "y", "z"}) ply.line("property " + coordinate + " " + axis);
    ply.line("element face 6").line("property list " + count + " " + index + " " + list_name);
    for (const auto& corner : kCubeCorners) {
        for (float c : corner) ply.value(coordinate, c);
        ply.end_item();
    }
    for (const auto& quad : kCubeQuads) {
        ply.list(count, index,
                 {double(quad[0]), double(quad[1]), double(quad[2]), double(quad[3])});
        ply.end_item();
    }
    return ply.bytes();
}

Imported import(const ScratchDir& dir, const std::string& bytes) {
    return import_bytes(import_ply, dir, "input.ply", bytes);
}

void expect_cube(const Imported& r) {
    ASSERT_FALSE(r.error) << r.error.message;
    ASSERT_EQ(r.soup.positions.size(), 8u);
    for (int v = 0; v < 8; ++v) {
        EXPECT_EQ(r.soup.positions[v].x, kCubeCorners[v][0]);
        EXPECT_EQ(r.soup.positions[v].y, kCubeCorners[v][1]);
        EXPECT_EQ(r.soup.positions[v].z, kCubeCorners[v][2]);
    }
    EXPECT_EQ(polygons(r.soup), kCubeQuads);
    EXPECT_TRUE(r.soup.corner_normal.empty());
    EXPECT_TRUE(r.soup.warnings.empty());
}

TEST(Ply, CubeInEachEncoding) {
    ScratchDir dir;
    for (const char* format : kEncodings) {
        SCOPED_TRACE(format);
        expect_cube(import(dir, cube(format)));
    }
}

TEST(Ply, EveryScalarTypeForCoordinatesCountsAndIndices) {
    ScratchDir dir;
    const char* const all[] = {"char",   "int8",    "uchar",  "uint8",  "short", "int16",
                               "ushort", "uint16",  "int",    "int32",  "uint",  "uint32",
                               "float",  "float32", "double", "float64"};
    const char* const integers[] = {"char",   "int8",   "uchar", "uint8", "short", "int16",
                                    "ushort", "uint16", "int",   "int32", "uint",  "uint32"};
    for (const char* format : kEncodings) {
        for (const char* coordinate : all) {
            SCOPED_TRACE(std::string(format) + " coordinates " + coordinate);
            expect_cube(import(dir, cube(format, coordinate)));
        }
        for (const char* integer : integers) {
            SCOPED_TRACE(std::string(format) + " counts and indices " + integer);
            expect_cube(import(dir, cube(format, "float", integer, integer, "vertex_index")));
        }
    }
}

TEST(Ply, BigEndianEqualsLittleEndianEqualsAscii) {
    ScratchDir dir;
    auto build = [](const char* format) {
        PlyBuilder ply(format);
        ply.line("element vertex 4")
            .line("property double x")
            .line("property double y")
            .line("property double z")
            .line("property float nx")
            .line("property float ny")
            .line("property float nz")
            .line("element face 2")
            .line("property list uchar uint vertex_indices");
        const double points[4][3] = {{0.1, -2.5, 1e-7}, {1234.5678, 0, -0}, {3, 1, 4}, {-1, 5, 9}};
        for (const auto& p : points) {
            ply.value("double", p[0]).value("double", p[1]).value("double", p[2]);
            ply.value("float", 0).value("float", 0.6).value("float", -0.8).end_item();
        }
        ply.list("uchar", "uint", {0, 1, 2}).end_item().list("uchar", "uint", {0, 2, 3}).end_item();
        return ply.bytes();
    };
    Imported little = import(dir, build("binary_little_endian"));
    Imported big = import(dir, build("binary_big_endian"));
    Imported ascii = import(dir, build("ascii"));
    for (const Imported* r : {&little, &big, &ascii}) {
        ASSERT_FALSE(r->error) << r->error.message;
        EXPECT_EQ(polygons(r->soup), (Polygons{{0, 1, 2}, {0, 2, 3}}));
        EXPECT_EQ(r->soup.corner_normal, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
        ASSERT_EQ(r->soup.normals.size(), 4u);
        EXPECT_EQ(r->soup.normals[3].y, 0.6f);
    }
    EXPECT_EQ(coordinates(little.soup.positions), coordinates(big.soup.positions));
    EXPECT_EQ(coordinates(little.soup.positions), coordinates(ascii.soup.positions));
    EXPECT_EQ(coordinates(little.soup.normals), coordinates(big.soup.normals));
    EXPECT_EQ(little.soup.positions[1].x, 1234.5678f);
    EXPECT_EQ(little.soup.positions[0].z, 1e-7f);
}

TEST(Ply, UnknownElementsAndPropertiesAreSkippedInEveryEncoding) {
    ScratchDir dir;
    for (const char* format : kEncodings) {
        SCOPED_TRACE(format);
        PlyBuilder ply(format);
        ply.line("element material 2")
            .line("property uchar red")
            .line("property list ushort double weights")
            .line("element vertex 3")
            .line("property short flags")
            .line("property float z")
            .line("property float y")
            .line("property list uint int8 tags")
            .line("property float x")
            .line("property float nx")  // a partial normal is no normal
            .line("element face 1")
            .line("property list uchar float texcoord")
            .line("property list uchar int vertex_indices")
            .line("property int face_flags")
            .line("element empty 1000000000000")  // no properties: nothing to read
            .line("element trailer 1")
            .line("property double stamp");
        ply.value("uchar", 1).list("ushort", "double", {0.5, 0.25}).end_item();
        ply.value("uchar", 2).list("ushort", "double", {}).end_item();
        for (int v = 0; v < 3; ++v) {
            ply.value("short", -7).value("float", v + 0.5).value("float", 10 + v);
            ply.list("uint", "int8", {1, -2, 3}).value("float", -v).value("float", 1).end_item();
        }
        ply.list("uchar", "float", {0.5, 0.5, 1, 1, 0, 0}).list("uchar", "int", {2, 1, 0});
        ply.value("int", 77).end_item();
        ply.value("double", 1.5).end_item();
        Imported r = import(dir, ply.bytes());
        ASSERT_FALSE(r.error) << r.error.message;
        EXPECT_EQ(coordinates(r.soup.positions),
                  (std::vector<std::vector<float>>{{0, 10, 0.5}, {-1, 11, 1.5}, {-2, 12, 2.5}}));
        EXPECT_EQ(polygons(r.soup), (Polygons{{2, 1, 0}}));
        EXPECT_TRUE(r.soup.normals.empty());
        EXPECT_TRUE(r.soup.warnings.empty());
    }
}

// A strip 0 1 2 3 4 gives 0 1 2, 2 1 3, 2 3 4 (every second triangle flipped to keep the
// winding); -1 restarts.
TEST(Ply, TristripsBecomeTrianglesWithAlternatingWinding) {
    ScratchDir dir;
    for (const char* format : kEncodings) {
        SCOPED_TRACE(format);
        PlyBuilder ply(format);
        ply.line("element vertex 8")
            .line("property float x")
            .line("property float y")
            .line("property float z")
            .line("element tristrips 1")
            .line("property list int int vertex_indices");
        for (int v = 0; v < 8; ++v)
            ply.value("float", v).value("float", 0).value("float", 0).end_item();
        ply.list("int", "int", {0, 1, 2, 3, 4, -1, 5, 6, -1, 5, 6, 7, -1}).end_item();
        Imported r = import(dir, ply.bytes());
        ASSERT_FALSE(r.error) << r.error.message;
        EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2}, {2, 1, 3}, {2, 3, 4}, {5, 6, 7}}));
    }
    // Unsigned strips write the restart as the type's largest value.
    PlyBuilder ply("binary_little_endian");
    ply.line("element vertex 4")
        .line("property float x")
        .line("property float y")
        .line("property float z")
        .line("element tristrips 1")
        .line("property list uchar ushort vertex_indices");
    for (int v = 0; v < 12; ++v) ply.value("float", v);
    ply.list("uchar", "ushort", {0, 1, 2, 65535, 1, 2, 3});
    Imported r = import(dir, ply.bytes());
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2}, {1, 2, 3}}));
}

TEST(Ply, HeaderWithCrLfLinesInEachEncoding) {
    ScratchDir dir;
    for (const char* format : kEncodings) {
        SCOPED_TRACE(format);
        std::string bytes = cube(format);
        const size_t data = bytes.find("end_header\n") + 11;
        std::string crlf;
        for (char c : bytes.substr(0, data))
            crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        expect_cube(import(dir, crlf + bytes.substr(data)));
    }
}

TEST(Ply, NormalsGiveOneNormalPerVertex) {
    ScratchDir dir;
    Imported r = import(dir,
                        "ply\nformat ascii 1.0\nelement vertex 3\n"
                        "property float x\nproperty float y\nproperty float z\n"
                        "property float nz\nproperty float ny\nproperty float nx\n"
                        "element face 1\nproperty list uchar int vertex_index\nend_header\n"
                        "0 0 0 1 0 0\n1 0 0 0.5 0.5 0\n0 1 0 0 0 -1\n3 2 0 1\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(coordinates(r.soup.normals),
              (std::vector<std::vector<float>>{{0, 0, 1}, {0, 0.5, 0.5}, {-1, 0, 0}}));
    EXPECT_EQ(r.soup.corner_normal, (std::vector<uint32_t>{2, 0, 1}));
}

TEST(Ply, BadIndicesAreErrors) {
    ScratchDir dir;
    const std::string head =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    Imported r = import(dir, head + "3 0 1 3\n");
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.message, "line 14: face 1: vertex index 3 out of range (3 vertices)");
    r = import(dir, head + "3 0 -1 2\n");
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.message, "line 14: face 1: vertex index -1 out of range (3 vertices)");
    r = import(dir, head + "3 0 1.5 2\n");
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.message, "line 14: bad vertex index '1.5' in face 1");

    for (const char* format : {"binary_little_endian", "binary_big_endian"}) {
        PlyBuilder ply(format);
        ply.line("element vertex 3")
            .line("property float x")
            .line("property float y")
            .line("property float z")
            .line("element face 1")
            .line("property list uchar int vertex_indices");
        for (int v = 0; v < 3; ++v) ply.value("float", v).value("float", 0).value("float", 0);
        ply.list("uchar", "int", {0, 1, 9});
        r = import(dir, ply.bytes());
        ASSERT_TRUE(r.error);
        const size_t end = ply.bytes().size();
        EXPECT_EQ(r.error.message, "byte " + std::to_string(end) +
                                       ": face 0: vertex index 9 out of range (3 vertices)");
    }
}

TEST(Ply, CountsBeyondTheFileAreRefusedBeforeAnythingIsReserved) {
    ScratchDir dir;
    std::string bytes = cube("binary_little_endian");
    const std::string eight = "element vertex 8\n";
    bytes.replace(bytes.find(eight), eight.size(), "element vertex 4294967295\n");
    const size_t data = bytes.find("end_header\n") + 11;
    Imported r = import(dir, bytes);
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.message, "vertex count 4294967295 needs 51539607540 bytes, file has " +
                                   std::to_string(bytes.size()) + " (" +
                                   std::to_string(bytes.size() - data) + " from byte " +
                                   std::to_string(data) + ")");

    bytes = cube("binary_little_endian");
    bytes.replace(bytes.find("element face 6"), 14, "element face 4000000000");
    r = import(dir, bytes);
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error.message.rfind("face count 4000000000 needs 4000000000 bytes", 0), 0u)
        << r.error.message;

    bytes = cube("ascii");
    bytes.replace(bytes.find(eight), eight.size(), "element vertex 99999999999\n");
    r = import(dir, bytes);
    ASSERT_TRUE(r.error);
    EXPECT_EQ(
        r.error.message.rfind("vertex count 99999999999 needs at least 599999999993 bytes", 0), 0u)
        << r.error.message;

    // A list length is checked against the bytes left before its items are read.
    PlyBuilder ply("binary_little_endian");
    ply.line("element vertex 3")
        .line("property float x")
        .line("property float y")
        .line("property float z")
        .line("element face 1")
        .line("property list uint int vertex_indices");
    for (int v = 0; v < 9; ++v) ply.value("float", 0);
    ply.value("uint", 4294967295.0).value("int", 0);
    r = import(dir, ply.bytes());
    ASSERT_TRUE(r.error);
    EXPECT_NE(r.error.message.find("face 0: list of 4294967295 items runs past the end"),
              std::string::npos)
        << r.error.message;
}

TEST(Ply, TruncatedBinaryAtEveryLengthFailsCleanly) {
    ScratchDir dir;
    for (const char* format : {"binary_little_endian", "binary_big_endian"}) {
        const std::string bytes = cube(format, "double", "ushort", "uint");
        for (size_t length = 0; length < bytes.size(); ++length) {
            Imported r = import(dir, bytes.substr(0, length));
            ASSERT_TRUE(r.error) << format << " cut at " << length;
            EXPECT_EQ(r.error.kind, ImportError::invalid);
            EXPECT_EQ(r.soup.positions.size(), 0u);  // a failed import adds nothing
            EXPECT_EQ(r.soup.polygon_count(), 0u);
        }
        expect_cube(import(dir, bytes));
    }
}

TEST(Ply, TruncatedAsciiNeverCrashes) {
    ScratchDir dir;
    const std::string bytes = cube("ascii");
    for (size_t length = 0; length < bytes.size(); ++length) {
        Imported r = import(dir, bytes.substr(0, length));
        // Cut inside the last number, the file can still be whole ("3" of "3 7"); else an error.
        if (!r.error) {
            EXPECT_EQ(r.soup.polygon_count(), 6u) << "cut at " << length;
        }
    }
}

TEST(Ply, MalformedHeadersAreErrors) {
    ScratchDir dir;
    struct Case {
        std::string text;
        const char* message;
    };
    const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
    const Case cases[] = {
        {"", "not a PLY file (the first line is not 'ply')"},
        {"plyx\n", "not a PLY file (the first line is not 'ply')"},
        {"ply\nformat ascii 1.0\nelement vertex 0\n", "the header has no 'end_header' line"},
        {"ply\nformat ascii\nend_header\n",
         "line 2: format needs an encoding and a version ('format ascii 1.0')"},
        {"ply\nformat ascii 2.0\nend_header\n",
         "line 2: unsupported PLY version '2.0' (1.0 is supported)"},
        {"ply\nformat binary 1.0\nend_header\n", "line 2: unknown format 'binary'"},
        {"ply\nelement vertex 0\nend_header\n", "line 3: no 'format' line"},
        {"ply\nformat ascii 1.0\nproperty float x\nend_header\n",
         "line 3: property before any element"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float32x x\nend_header\n",
         "line 4: unknown type 'float32x'"},
        {"ply\nformat ascii 1.0\nelement vertex -1\nend_header\n",
         "line 3: bad element count '-1'"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
         "end_header\n0 0\n",
         "line 3: vertex element has no 'z' property"},
        {"ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
             "element face 0\n"
             "property list float int vertex_indices\nend_header\n0 0 0\n",
         "line 8: list count type 'float' is not an integer type"},
        {"ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
             "element face 0\n"
             "property list uchar float vertex_indices\nend_header\n0 0 0\n",
         "line 7: 'vertex_indices' of 'face' is not of an integer type"},
        {"ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
             "element face 0\n"
             "property int vertex_indices\nend_header\n0 0 0\n",
         "line 7: 'vertex_indices' of 'face' is not a list"},
        {"ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
             "element face 0\n"
             "property list uchar int corners\nend_header\n0 0 0\n",
         "line 7: element 'face' has no 'vertex_indices' list"},
        {"ply\nformat ascii 1.0\nelement vertex 1\n" + xyz + "element vertex 1\nend_header\n",
         "line 7: second element 'vertex' (the first is on line 3)"},
        {"ply\nformat ascii 1.0\nelement vertex 1\n" + xyz + "property float x\nend_header\n",
         "line 3: vertex property 'x' appears twice"},
        {"ply\nformat ascii 1.0\nbogus line\nend_header\n",
         "line 3: unknown header line 'bogus line'"},
        {"ply\nformat ascii 1.0\nelement vertex 2\n" + xyz + "end_header\n0 0 0\n1 1    \n",
         "line 9: file ends inside vertex 1 of 2"},
        {"ply\nformat ascii 1.0\nelement vertex 1\n" + xyz + "end_header\n0 zero 0\n",
         "line 8: bad number 'zero' in vertex 0"},
    };
    for (const Case& c : cases) {
        Imported r = import(dir, c.text);
        ASSERT_TRUE(r.error) << c.text;
        EXPECT_EQ(r.error.kind, ImportError::invalid);
        EXPECT_EQ(r.error.message, c.message);
    }
}

TEST(Ply, ShortFacesEdgesAndPointCloudsWarn) {
    ScratchDir dir;
    Imported r = import(dir,
                        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                        "property float y\nproperty float z\nelement face 3\n"
                        "property list uchar int vertex_indices\nelement edge 2\n"
                        "property int vertex1\nproperty int vertex2\nend_header\n"
                        "0 0 0\n1 0 0\n0 1 0\n2 0 1\n0\n3 0 1 2\n0 1\n1 2\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(polygons(r.soup), (Polygons{{0, 1, 2}}));
    EXPECT_EQ(r.soup.warnings,
              (std::vector<std::string>{"skipped 2 faces with fewer than 3 corners",
                                        "skipped 2 line elements ('edge')"}));
    r = import(dir,
               "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
               "property float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n");
    ASSERT_FALSE(r.error) << r.error.message;
    EXPECT_EQ(r.soup.positions.size(), 2u);
    EXPECT_EQ(r.soup.warnings,
              (std::vector<std::string>{"no 'face' or 'tristrips' element: skipped 2 points"}));
}

}  // namespace
}  // namespace inkbake::testing
