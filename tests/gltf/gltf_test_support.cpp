// gltf_test_support.cpp — helpers for the glTF importer tests.
#include "gltf_test_support.h"

#include <stdlib.h>
#include <sys/stat.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gltf_test {
namespace {

std::string base64(const std::string& bytes) {
    static const char* const alphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const uint32_t v = uint32_t(uint8_t(bytes[i])) << 16 |
                           uint32_t(uint8_t(bytes[i + 1])) << 8 | uint8_t(bytes[i + 2]);
        for (int shift = 18; shift >= 0; shift -= 6) out += alphabet[(v >> shift) & 63];
    }
    if (i < bytes.size()) {
        uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) v |= uint32_t(uint8_t(bytes[i + 1])) << 8;
        out += alphabet[(v >> 18) & 63];
        out += alphabet[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? alphabet[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

void append_u32(std::string& out, uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) out += char((v >> shift) & 0xFF);
}

}  // namespace

std::string testdata(const std::string& relative) {
    return std::string(INKFIN_TESTDATA_DIR) + "/" + relative;
}

bool file_exists(const std::string& path) {
    struct stat info {};
    return ::stat(path.c_str(), &info) == 0;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

TempDir::TempDir() {
    std::string pattern = std::filesystem::temp_directory_path().string() + "/inkfin-gltf-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
        ADD_FAILURE() << "mkdtemp failed: " << std::strerror(errno);
    }
    root_ = pattern;
}

TempDir::~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
}

std::string TempDir::write(const std::string& name, const std::string& bytes) const {
    const std::string file = path(name);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out) ADD_FAILURE() << "cannot write " << file;
    return file;
}

int BufferBuilder::add_view(const std::string& data, size_t stride) {
    while (bytes_.size() % 4 != 0) bytes_ += '\0';
    Json view = {{"buffer", 0}, {"byteOffset", bytes_.size()}, {"byteLength", data.size()}};
    if (stride != 0) view["byteStride"] = stride;
    bytes_ += data;
    doc_["bufferViews"].push_back(view);
    return int(doc_["bufferViews"].size()) - 1;
}

int BufferBuilder::add_accessor(int view, int component_type, size_t count, const char* type,
                                size_t byte_offset, bool normalized) {
    Json accessor = {{"componentType", component_type}, {"count", count}, {"type", type}};
    if (view >= 0) accessor["bufferView"] = view;
    if (byte_offset != 0) accessor["byteOffset"] = byte_offset;
    if (normalized) accessor["normalized"] = true;
    doc_["accessors"].push_back(accessor);
    return int(doc_["accessors"].size()) - 1;
}

int BufferBuilder::add_vec3(const std::vector<float>& xyz) {
    return add_accessor(add_view(raw_floats(xyz)), 5126, xyz.size() / 3, "VEC3");
}

int BufferBuilder::add_indices(const std::vector<uint32_t>& indices, int component_type) {
    std::string data;
    for (uint32_t i : indices) {
        if (component_type == 5121) data += char(i);
        if (component_type == 5123) data += raw_u16({i});
        if (component_type == 5125) data += raw_u32({i});
    }
    return add_accessor(add_view(data), component_type, indices.size(), "SCALAR");
}

void BufferBuilder::finish_embedded() {
    if (bytes_.empty()) return;  // tinygltf refuses an empty buffer; then there is none
    doc_["buffers"] =
        Json::array({{{"byteLength", bytes_.size()},
                      {"uri", "data:application/octet-stream;base64," + base64(bytes_)}}});
}

void BufferBuilder::finish_external(const std::string& uri) {
    doc_["buffers"] = Json::array({{{"byteLength", bytes_.size()}, {"uri", uri}}});
}

void BufferBuilder::finish_for_glb() {
    doc_["buffers"] = Json::array({{{"byteLength", bytes_.size()}}});
}

std::string raw_floats(const std::vector<float>& values) {
    std::string out(values.size() * 4, '\0');
    std::memcpy(out.data(), values.data(), out.size());  // the test hosts are little-endian
    return out;
}

std::string raw_u16(const std::vector<uint32_t>& values) {
    std::string out;
    for (uint32_t v : values) out += {char(v & 0xFF), char((v >> 8) & 0xFF)};
    return out;
}

std::string raw_u32(const std::vector<uint32_t>& values) {
    std::string out;
    for (uint32_t v : values) append_u32(out, v);
    return out;
}

std::string make_glb(const std::string& json, const std::string& bin) {
    std::string padded_json = json;
    while (padded_json.size() % 4 != 0) padded_json += ' ';
    std::string padded_bin = bin;
    while (padded_bin.size() % 4 != 0) padded_bin += '\0';
    const size_t total = 12 + 8 + padded_json.size() + (bin.empty() ? 0 : 8 + padded_bin.size());
    std::string glb = "glTF";
    append_u32(glb, 2);
    append_u32(glb, uint32_t(total));
    append_u32(glb, uint32_t(padded_json.size()));
    glb += "JSON";
    glb += padded_json;
    if (!bin.empty()) {
        append_u32(glb, uint32_t(padded_bin.size()));
        glb += std::string("BIN\0", 4);
        glb += padded_bin;
    }
    return glb;
}

Json one_triangle_document() {
    Json doc = {{"asset", {{"version", "2.0"}}},
                {"scenes", Json::array({{{"nodes", {0}}}})},
                {"nodes", Json::array({{{"mesh", 0}}})}};
    BufferBuilder buffer(doc);
    const int position = buffer.add_vec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
    doc["meshes"] =
        Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", position}}}}})}}});
    buffer.finish_embedded();
    return doc;
}

Imported import_path(const std::string& path) {
    Imported result;
    result.error = inkbake::import_gltf(path, result.soup);
    return result;
}

Imported import_document(const TempDir& dir, const Json& doc, const std::string& name) {
    return import_path(dir.write(name, doc.dump()));
}

void expect_consistent(const PolygonSoup& soup) {
    ASSERT_FALSE(soup.face_offsets.empty());
    EXPECT_EQ(soup.face_offsets.front(), 0u);
    EXPECT_EQ(soup.face_offsets.back(), soup.corner_position.size());
    for (size_t i = 0; i + 1 < soup.face_offsets.size(); ++i) {
        ASSERT_EQ(soup.face_offsets[i + 1] - soup.face_offsets[i], 3u);
    }
    for (uint32_t p : soup.corner_position) ASSERT_LT(p, soup.positions.size());
    if (!soup.corner_normal.empty()) {
        ASSERT_EQ(soup.corner_normal.size(), soup.corner_position.size());
        for (uint32_t n : soup.corner_normal) {
            ASSERT_TRUE(n == inkbake::kNoNormal || n < soup.normals.size());
        }
    }
}

bool is_empty(const PolygonSoup& soup) {
    return soup.positions.empty() && soup.normals.empty() && soup.polygon_count() == 0 &&
           soup.corner_normal.empty() && soup.warnings.empty();
}

Imported import_bytes(const TempDir& dir, const std::string& bytes, const std::string& name) {
    Imported result = import_path(dir.write(name, bytes));
    if (result.error) {
        EXPECT_FALSE(result.error.message.empty());
        EXPECT_EQ(result.error.message.find('\n'), std::string::npos) << result.error.message;
        EXPECT_TRUE(is_empty(result.soup)) << "a failed import changed the soup";
    } else {
        expect_consistent(result.soup);
    }
    return result;
}

std::vector<std::array<Vec3f, 3>> triangles_of(const PolygonSoup& soup) {
    std::vector<std::array<Vec3f, 3>> result;
    for (size_t i = 0; i < soup.polygon_count(); ++i) {
        const uint32_t begin = soup.face_offsets[i];
        EXPECT_EQ(soup.face_offsets[i + 1] - begin, 3u) << "polygon " << i;
        result.push_back({soup.positions[soup.corner_position[begin]],
                          soup.positions[soup.corner_position[begin + 1]],
                          soup.positions[soup.corner_position[begin + 2]]});
    }
    return result;
}

Vec3f face_normal(const std::array<Vec3f, 3>& t) {
    const Vec3f u{t[1].x - t[0].x, t[1].y - t[0].y, t[1].z - t[0].z};
    const Vec3f v{t[2].x - t[0].x, t[2].y - t[0].y, t[2].z - t[0].z};
    return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}

bool has_warning(const PolygonSoup& soup, const std::string& text) {
    for (const std::string& warning : soup.warnings) {
        if (warning.find(text) != std::string::npos) return true;
    }
    return false;
}

std::string all_warnings(const PolygonSoup& soup) {
    std::string joined;
    for (const std::string& warning : soup.warnings) joined += "\n  " + warning;
    return joined.empty() ? " (no warnings)" : joined;
}

}  // namespace gltf_test
