// gltf_test_support.h — what the glTF importer tests share: test data paths, a temporary
// folder, a builder for small glTF files written by the tests themselves, and ways to look at
// the resulting soup.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "importers.h"

namespace gltf_test {

using Json = nlohmann::json;
using inkbake::ImportError;
using inkbake::PolygonSoup;
using inkbake::Vec3f;

// INKFIN_TESTDATA_DIR + "/" + relative.
std::string testdata(const std::string& relative);

// Tests that read ../shared/testdata skip themselves where it is absent.
#define SKIP_WITHOUT_TESTDATA(relative)                                               \
    do {                                                                              \
        if (!gltf_test::file_exists(gltf_test::testdata(relative))) {                 \
            GTEST_SKIP() << "test data not found: " << gltf_test::testdata(relative); \
        }                                                                             \
    } while (0)

bool file_exists(const std::string& path);
std::string read_file(const std::string& path);

// A fresh folder under the system's temporary directory, removed with everything in it.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string path(const std::string& name) const { return root_ + "/" + name; }
    // Writes `bytes` to `name` and returns its path.
    std::string write(const std::string& name, const std::string& bytes) const;

private:
    std::string root_;
};

// Builds the binary side of a glTF document: one buffer, views, accessors.
class BufferBuilder {
public:
    explicit BufferBuilder(Json& doc) : doc_(doc) {}
    // A bufferView over `bytes` (4-byte aligned in the buffer); `stride` 0 leaves it out.
    int add_view(const std::string& bytes, size_t stride = 0);
    int add_accessor(int view, int component_type, size_t count, const char* type,
                     size_t byte_offset = 0, bool normalized = false);
    int add_vec3(const std::vector<float>& xyz);  // FLOAT VEC3
    int add_indices(const std::vector<uint32_t>& indices, int component_type = 5125);
    const std::string& bytes() const { return bytes_; }
    // Sets doc.buffers to the one buffer: embedded as a base64 data: URI, as an external file
    // (the caller writes bytes() to `uri`), or as a GLB's BIN chunk (no URI).
    void finish_embedded();
    void finish_external(const std::string& uri);
    void finish_for_glb();

private:
    Json& doc_;
    std::string bytes_;
};

std::string raw_floats(const std::vector<float>& values);
std::string raw_u16(const std::vector<uint32_t>& values);
std::string raw_u32(const std::vector<uint32_t>& values);

// A GLB container around `json` and `bin`.
std::string make_glb(const std::string& json, const std::string& bin);

// A valid document with one triangle (0,0,0) (1,0,0) (0,1,0), facing +Z, in one node.
Json one_triangle_document();

struct Imported {
    ImportError error;
    PolygonSoup soup;
};
Imported import_path(const std::string& path);
// Writes `doc` (and nothing else) into `dir` as `name` and imports it.
Imported import_document(const TempDir& dir, const Json& doc, const std::string& name = "t.gltf");

// The invariants of a PolygonSoup that the bake relies on.
void expect_consistent(const PolygonSoup& soup);
// Nothing in it: what a failed import must leave a fresh soup as.
bool is_empty(const PolygonSoup& soup);
// Imports `bytes` written to `name` in `dir`; the result must be a clean error (one line, the
// soup untouched) or a consistent soup.
Imported import_bytes(const TempDir& dir, const std::string& bytes, const std::string& name);

// The soup's polygons as position triples (every polygon the importer makes has 3 corners).
std::vector<std::array<Vec3f, 3>> triangles_of(const PolygonSoup& soup);
Vec3f face_normal(const std::array<Vec3f, 3>& triangle);  // from the winding, unnormalized
bool has_warning(const PolygonSoup& soup, const std::string& text);
std::string all_warnings(const PolygonSoup& soup);  // for failure messages

}  // namespace gltf_test
