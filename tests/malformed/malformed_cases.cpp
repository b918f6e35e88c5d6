// malformed_cases.cpp — the damaged inputs. Each valid seed file is small (a cube, or a glTF
// triangle pair) so that thousands of cases run in seconds; every edit of an .emesh file that is
// not about hashes recomputes the hashes, so the check that must catch it is the structural one.
#include "malformed_cases.h"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "emesh.h"
#include "gltf_test_support.h"
#include "sample_files.h"
#include "test_meshes_obj.h"

namespace malformed {
namespace {

using Json = nlohmann::json;
using gltf_test::BufferBuilder;

const std::vector<Outcome> kOnlyError = {Outcome::clean_error};
const std::vector<Outcome> kErrorOrRepair = {Outcome::clean_error, Outcome::repaired};
const std::vector<Outcome> kOnlyRepair = {Outcome::repaired};
const std::vector<Outcome> kAny = {Outcome::clean_error, Outcome::repaired, Outcome::accepted};

// ---- the valid seeds ----------------------------------------------------------------------

// The cube of the other tests: corner i has x, y, z = ±1 by bits 0, 1, 2; outward quads.
const float kCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                             {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};
const int kQuad[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

template <typename T>
void append(std::string& out, T value) {
    out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

std::string ply_header(const std::string& format, const std::string& vertex_count, const std::string& face_count) {
    return "ply\nformat " + format + "\nelement vertex " + vertex_count +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face " + face_count +
           "\nproperty list uchar int vertex_indices\nend_header\n";
}

// Binary little-endian PLY cube; `x0` replaces corner 0's x, `index` the first face's first index.
std::string ply_binary_cube(float x0 = -1.0f, int32_t index = 0, const std::string& format = "binary_little_endian 1.0",
                            const std::string& vertex_count = "8", const std::string& face_count = "6") {
    std::string out = ply_header(format, vertex_count, face_count);
    for (int i = 0; i < 8; ++i)
        for (int a = 0; a < 3; ++a) append(out, i == 0 && a == 0 ? x0 : kCorner[i][a]);
    for (int f = 0; f < 6; ++f) {
        append(out, uint8_t(4));
        for (int k = 0; k < 4; ++k) append(out, int32_t(f == 0 && k == 0 ? index : kQuad[f][k]));
    }
    return out;
}

std::string ply_ascii_cube() {
    std::ostringstream out;
    out << ply_header("ascii 1.0", "8", "6");
    for (const auto& c : kCorner) out << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
    for (const auto& q : kQuad) out << "4 " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
    return out.str();
}

std::string off_cube(const std::string& counts = "8 6 0", int index = 0) {
    std::ostringstream out;
    out << "OFF\n" << counts << '\n';
    for (const auto& c : kCorner) out << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
    for (int f = 0; f < 6; ++f)
        out << "4 " << (f == 0 ? index : kQuad[f][0]) << ' ' << kQuad[f][1] << ' ' << kQuad[f][2] << ' '
            << kQuad[f][3] << '\n';
    return out.str();
}

// Binary STL cube (12 triangles); `count` is the header's triangle count, `x0` the first x.
std::string stl_binary_cube(uint32_t count = 12, float x0 = -1.0f) {
    std::string out(80, ' ');
    append(out, count);
    bool first = true;
    for (const auto& q : kQuad)
        for (int t = 0; t < 2; ++t) {
            const int corners[3] = {q[0], q[1 + t], q[2 + t]};
            for (int a = 0; a < 3; ++a) append(out, 0.0f);  // normal: readers recompute it
            for (int corner : corners)
                for (int a = 0; a < 3; ++a) {
                    append(out, first && a == 0 ? x0 : kCorner[corner][a]);
                }
            first = false;
            append(out, uint16_t(0));
        }
    return out;
}

// OBJ cube with line `vertex` (1-based) replaced by `replacement` and the faces as given.
std::string obj_cube_with(int vertex, const std::string& replacement, const std::string& extra_face = "") {
    std::ostringstream out;
    for (int i = 0; i < 8; ++i) {
        if (i + 1 == vertex) out << "v " << replacement << '\n';
        else out << "v " << kCorner[i][0] << ' ' << kCorner[i][1] << ' ' << kCorner[i][2] << '\n';
    }
    for (const auto& q : kQuad) out << "f " << q[0] + 1 << ' ' << q[1] + 1 << ' ' << q[2] + 1 << ' ' << q[3] + 1 << '\n';
    out << extra_face;
    return out.str();
}

// Two triangles side by side (six vertices), as a glTF document with an embedded or GLB buffer.
Json two_triangle_document(const std::vector<float>& positions, const std::vector<uint32_t>& indices, bool for_glb) {
    Json doc = {{"asset", {{"version", "2.0"}}},
                {"scenes", Json::array({{{"nodes", {0}}}})},
                {"scene", 0},
                {"nodes", Json::array({{{"mesh", 0}}})}};
    BufferBuilder buffer(doc);
    const int position = buffer.add_vec3(positions);
    Json primitive = {{"attributes", {{"POSITION", position}}}};
    if (!indices.empty()) primitive["indices"] = buffer.add_indices(indices);
    doc["meshes"] = Json::array({{{"primitives", Json::array({primitive})}}});
    if (for_glb) {
        buffer.finish_for_glb();
        doc["__bin"] = buffer.bytes();  // carried to glb_of(); removed there
    } else {
        buffer.finish_embedded();
    }
    return doc;
}

const std::vector<float> kTwoTriangles = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 3, 0, 0, 2, 1, 0};

std::string glb_of(Json doc) {
    const std::string bin = doc["__bin"].get<std::string>();
    doc.erase("__bin");
    return gltf_test::make_glb(doc.dump(), bin);
}

std::string gltf_seed() { return two_triangle_document(kTwoTriangles, {}, false).dump(); }
std::string glb_seed() { return glb_of(two_triangle_document(kTwoTriangles, {}, true)); }

// ---- .emesh edits -------------------------------------------------------------------------

std::string as_string(const std::vector<uint8_t>& bytes) { return std::string(bytes.begin(), bytes.end()); }

emesh::SectionEntry* entry_for(std::vector<uint8_t>& bytes, uint32_t tag) {
    emesh::Header header;
    std::memcpy(&header, bytes.data(), sizeof header);
    for (uint32_t i = 0; i < header.section_count; ++i) {
        auto* entry = reinterpret_cast<emesh::SectionEntry*>(bytes.data() + header.table_offset + i * header.entry_size);
        if (entry->tag == tag) return entry;
    }
    return nullptr;
}

// Recomputes every section's hash and the table hash after an edit.
void rehash_all(std::vector<uint8_t>& bytes) {
    emesh::Header header;
    std::memcpy(&header, bytes.data(), sizeof header);
    for (uint32_t i = 0; i < header.section_count; ++i) {
        auto* entry = reinterpret_cast<emesh::SectionEntry*>(bytes.data() + header.table_offset + i * header.entry_size);
        if (entry->offset + entry->size <= bytes.size()) entry->hash = emesh::xxh64(bytes.data() + entry->offset, entry->size);
    }
    format_test::rehash_table(bytes);
}

// Writes `value` at byte `at` of section `tag`'s payload, then rehashes.
template <typename T>
std::string emesh_payload_edit(std::vector<uint8_t> bytes, uint32_t tag, size_t at, T value) {
    emesh::SectionEntry* entry = entry_for(bytes, tag);
    std::memcpy(bytes.data() + entry->offset + at, &value, sizeof value);
    rehash_all(bytes);
    return as_string(bytes);
}

// Writes `value` at byte `at` of the header, then rehashes the table, unless the edit moves the
// table out of the file (there is nothing to hash then, and the table hash check stays armed).
template <typename T>
std::string emesh_header_edit(std::vector<uint8_t> bytes, size_t at, T value, bool rehash = true) {
    std::memcpy(bytes.data() + at, &value, sizeof value);
    if (rehash) format_test::rehash_table(bytes);
    return as_string(bytes);
}

// Sets a section entry's count (and, when `size_too`, its size = count * stride, which may wrap).
std::string emesh_count_edit(std::vector<uint8_t> bytes, uint32_t tag, uint64_t count, bool size_too) {
    emesh::SectionEntry* entry = entry_for(bytes, tag);
    entry->count = count;
    if (size_too) entry->size = count * entry->stride;
    format_test::rehash_table(bytes);
    return as_string(bytes);
}

std::vector<uint8_t> cube_with_seeds(const emesh::Seed& seed) {
    static std::vector<emesh::Seed> seeds;
    seeds = {{0, 0, {0.2f, 0.3f, 0.5f}, 0.25f}, seed};
    return format_test::cube_file_with({{emesh::kTagSeeds, sizeof(emesh::Seed), seeds.size(), seeds.data()}});
}

// ---- the kinds ----------------------------------------------------------------------------

struct Seed {
    std::string format;
    std::string bytes;
    bool must_catch_every_damage;  // .emesh: hashes and sizes catch every cut and every flip
};

std::vector<Seed> seeds() {
    return {{"emesh", as_string(format_test::cube_file()), true},
            {"obj", inkfin_test::kCubeObj, false},
            {"ply", ply_binary_cube(), false},
            {"ply", ply_ascii_cube(), false},
            {"off", off_cube(), false},
            {"stl", stl_binary_cube(), false},
            {"gltf", gltf_seed(), false},
            {"glb", glb_seed(), false}};
}

void add_truncated(std::vector<Case>& cases) {
    for (const Seed& seed : seeds()) {
        const size_t size = seed.bytes.size();
        std::vector<size_t> cuts;
        for (size_t i = 1; i <= 40; ++i) cuts.push_back(size * i / 41);
        for (size_t n : {size_t(1), size_t(8), size_t(12), size_t(20), size_t(127), size_t(128), size - 1}) cuts.push_back(n);
        std::sort(cuts.begin(), cuts.end());
        cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
        for (size_t cut : cuts) {
            if (cut == 0 || cut >= size) continue;
            cases.push_back({"truncated", seed.format, "cut to " + std::to_string(cut) + " of " + std::to_string(size),
                             seed.bytes.substr(0, cut), seed.must_catch_every_damage ? kOnlyError : kAny});
        }
    }
}

void add_bit_flipped(std::vector<Case>& cases) {
    std::mt19937_64 random(20261214);
    for (const Seed& seed : seeds()) {
        for (int i = 0; i < 120; ++i) {
            std::string bytes = seed.bytes;
            const size_t at = random() % bytes.size();
            const int bit = int(random() % 8);
            bytes[at] = char(uint8_t(bytes[at]) ^ (1u << bit));
            cases.push_back({"bit-flipped", seed.format, "bit " + std::to_string(bit) + " of byte " + std::to_string(at),
                             bytes, seed.must_catch_every_damage ? kOnlyError : kAny});
        }
    }
}

void add_bad_version(std::vector<Case>& cases) {
    const std::vector<uint8_t> cube = format_test::cube_file();
    for (uint16_t major : {uint16_t(0), uint16_t(2), uint16_t(0xFFFF)})
        cases.push_back({"bad version", "emesh", "major " + std::to_string(major),
                         emesh_header_edit(cube, offsetof(emesh::Header, major), major), kOnlyError});
    // A newer minor of major 1 is read by design (SPEC.md, version policy): the control case.
    cases.push_back({"bad version", "emesh", "minor 99 (readable by the version policy)",
                     emesh_header_edit(cube, offsetof(emesh::Header, minor), uint16_t(99)), {Outcome::accepted}});
    cases.push_back({"bad version", "emesh", "header_size 64",
                     emesh_header_edit(cube, offsetof(emesh::Header, header_size), uint32_t(64)), kOnlyError});
    cases.push_back({"bad version", "emesh", "entry_size 40",
                     emesh_header_edit(cube, offsetof(emesh::Header, entry_size), uint32_t(40)), kOnlyError});
    for (const char* version : {"1.0", "3.0", "two"}) {
        Json doc = Json::parse(gltf_seed());
        doc["asset"]["version"] = version;
        cases.push_back({"bad version", "gltf", std::string("asset.version ") + version, doc.dump(), kOnlyError});
    }
    for (uint32_t version : {1u, 3u}) {
        std::string glb = glb_seed();
        std::memcpy(&glb[4], &version, 4);
        cases.push_back({"bad version", "glb", "GLB container version " + std::to_string(version), glb, kOnlyError});
    }
    for (const char* format : {"binary_little_endian 2.0", "binary_middle_endian 1.0", "ascii 0.5"})
        cases.push_back({"bad version", "ply", std::string("format ") + format, ply_binary_cube(-1.0f, 0, format), kOnlyError});
}

void add_huge_counts(std::vector<Case>& cases) {
    const std::vector<uint8_t> cube = format_test::cube_file();
    cases.push_back({"huge counts", "emesh", "VERT count 2^40", emesh_count_edit(cube, emesh::kTagVertices, 1ull << 40, false), kOnlyError});
    cases.push_back({"huge counts", "emesh", "VERT count and size 2^40 elements", emesh_count_edit(cube, emesh::kTagVertices, 1ull << 40, true), kOnlyError});
    cases.push_back({"huge counts", "emesh", "TRIS count 2^62 (size wraps)", emesh_count_edit(cube, emesh::kTagTriangles, 1ull << 62, true), kOnlyError});
    cases.push_back({"huge counts", "emesh", "EVOS count 2^64-1", emesh_count_edit(cube, emesh::kTagEvos, ~0ull, true), kOnlyError});
    cases.push_back({"huge counts", "emesh", "section_count 2^31",
                     emesh_header_edit(cube, offsetof(emesh::Header, section_count), uint32_t(1u << 31), false), kOnlyError});
    cases.push_back({"huge counts", "emesh", "file_size 2^63",
                     emesh_header_edit(cube, offsetof(emesh::Header, file_size), uint64_t(1ull << 63)), kOnlyError});
    cases.push_back({"huge counts", "emesh", "table_offset 2^64-8",
                     emesh_header_edit(cube, offsetof(emesh::Header, table_offset), uint64_t(~0ull - 7), false), kOnlyError});

    cases.push_back({"huge counts", "ply", "element vertex 4000000000", ply_binary_cube(-1, 0, "binary_little_endian 1.0", "4000000000"), kOnlyError});
    cases.push_back({"huge counts", "ply", "element face 4294967295", ply_binary_cube(-1, 0, "binary_little_endian 1.0", "8", "4294967295"), kOnlyError});
    cases.push_back({"huge counts", "ply", "element vertex 2^64", ply_binary_cube(-1, 0, "binary_little_endian 1.0", "18446744073709551616"), kOnlyError});
    cases.push_back({"huge counts", "off", "4000000000 vertices", off_cube("4000000000 6 0"), kOnlyError});
    cases.push_back({"huge counts", "off", "4000000000 faces", off_cube("8 4000000000 0"), kOnlyError});
    for (uint32_t count : {0xFFFFFFFFu, 1u << 31, 13u})
        cases.push_back({"huge counts", "stl", "binary triangle count " + std::to_string(count), stl_binary_cube(count), kOnlyError});

    const auto gltf_edit = [&](const std::string& name, const std::function<void(Json&)>& edit) {
        Json doc = Json::parse(gltf_seed());
        edit(doc);
        cases.push_back({"huge counts", "gltf", name, doc.dump(), kOnlyError});
        Json glb_doc = two_triangle_document(kTwoTriangles, {}, true);
        edit(glb_doc);
        cases.push_back({"huge counts", "glb", name, glb_of(glb_doc), kOnlyError});
    };
    gltf_edit("accessor count 2^40", [](Json& d) { d["accessors"][0]["count"] = 1ull << 40; });
    gltf_edit("accessor count 2^32-1", [](Json& d) { d["accessors"][0]["count"] = 0xFFFFFFFFull; });
    gltf_edit("bufferView byteLength 2^50", [](Json& d) { d["bufferViews"][0]["byteLength"] = 1ull << 50; });
    gltf_edit("buffer byteLength 2^62", [](Json& d) { d["buffers"][0]["byteLength"] = 1ull << 62; });
    gltf_edit("accessor byteOffset 2^63", [](Json& d) { d["accessors"][0]["byteOffset"] = 1ull << 63; });
    std::string glb = glb_seed();
    const uint32_t huge = 0xFFFFFFF0u;
    std::string cut = glb;
    std::memcpy(&cut[12], &huge, 4);
    cases.push_back({"huge counts", "glb", "JSON chunk length 2^32-16", cut, kOnlyError});
    std::memcpy(&glb[8], &huge, 4);
    cases.push_back({"huge counts", "glb", "container length 2^32-16", glb, kOnlyError});
}

void add_out_of_range(std::vector<Case>& cases) {
    const std::vector<uint8_t> cube = format_test::cube_file();
    cases.push_back({"out-of-range indices", "emesh", "triangle vertex 8 of 8", emesh_payload_edit(cube, emesh::kTagTriangles, 4, uint32_t(8)), kOnlyError});
    cases.push_back({"out-of-range indices", "emesh", "triangle vertex 2^32-1", emesh_payload_edit(cube, emesh::kTagTriangles, 0, ~0u), kOnlyError});
    cases.push_back({"out-of-range indices", "emesh", "edge v0 8", emesh_payload_edit(cube, emesh::kTagEdges, offsetof(emesh::Edge, v0), uint32_t(8)), kOnlyError});
    cases.push_back({"out-of-range indices", "emesh", "edge v3 1000", emesh_payload_edit(cube, emesh::kTagEdges, 32 + offsetof(emesh::Edge, v3), uint32_t(1000)), kOnlyError});
    cases.push_back({"out-of-range indices", "emesh", "edge f1 12 of 12", emesh_payload_edit(cube, emesh::kTagEdges, offsetof(emesh::Edge, f1), uint32_t(12)), kOnlyError});
    cases.push_back({"out-of-range indices", "emesh", "seed face 12 of 12",
                     as_string(cube_with_seeds({12, 1, {0.2f, 0.3f, 0.5f}, 0.5f})), kOnlyError});
    cases.push_back({"out-of-range indices", "emesh", "seed face 2^32-1",
                     as_string(cube_with_seeds({~0u, 1, {0.2f, 0.3f, 0.5f}, 0.5f})), kOnlyError});

    for (const char* face : {"f 1 2 9\n", "f 0 1 2\n", "f -9 1 2\n", "f 1 2 99999999999\n", "f 1 2 -99999999999\n"})
        cases.push_back({"out-of-range indices", "obj", std::string("extra face ") + face, obj_cube_with(0, "", face), kErrorOrRepair});
    for (int32_t index : {8, -1, 2147483647})
        cases.push_back({"out-of-range indices", "ply", "face index " + std::to_string(index), ply_binary_cube(-1, index), kErrorOrRepair});
    for (int index : {8, -1})
        cases.push_back({"out-of-range indices", "off", "face index " + std::to_string(index), off_cube("8 6 0", index), kErrorOrRepair});
    for (bool glb : {false, true}) {
        const std::string format = glb ? "glb" : "gltf";
        const auto add = [&](const std::string& name, Json doc, const std::vector<Outcome>& allowed) {
            cases.push_back({"out-of-range indices", format, name, glb ? glb_of(doc) : doc.dump(), allowed});
        };
        add("index 6 of 6 vertices", two_triangle_document(kTwoTriangles, {0, 1, 2, 3, 4, 6}, glb), kErrorOrRepair);
        add("index 2^32-1", two_triangle_document(kTwoTriangles, {0, 1, 2, 3, 4, 0xFFFFFFFFu}, glb), kErrorOrRepair);
        Json doc = two_triangle_document(kTwoTriangles, {}, glb);
        doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 7;
        add("POSITION accessor 7 of 1", doc, kOnlyError);
        doc = two_triangle_document(kTwoTriangles, {}, glb);
        doc["nodes"][0]["mesh"] = 3;
        add("node mesh 3 of 1", doc, kOnlyError);
        doc = two_triangle_document(kTwoTriangles, {}, glb);
        doc["accessors"][0]["bufferView"] = 9;
        add("accessor bufferView 9 of 1", doc, kOnlyError);
        doc = two_triangle_document(kTwoTriangles, {}, glb);
        doc["bufferViews"][0]["buffer"] = 4;
        add("bufferView buffer 4 of 1", doc, kOnlyError);
        doc = two_triangle_document(kTwoTriangles, {}, glb);
        doc["scenes"][0]["nodes"] = {5};
        add("scene node 5 of 1", doc, kOnlyError);
        doc = two_triangle_document(kTwoTriangles, {}, glb);
        doc["scene"] = 2;
        add("default scene 2 of 1", doc, kOnlyError);
    }
}

void add_nan(std::vector<Case>& cases) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (const char* value : {"nan 1 1", "1 inf 1", "1 1 -inf", "1e39 1 1"})
        cases.push_back({"NaN", "obj", std::string("vertex 8 = ") + value, obj_cube_with(8, value), kOnlyRepair});
    std::string all_nan;
    for (int i = 0; i < 3; ++i) all_nan += "v nan nan nan\n";
    cases.push_back({"NaN", "obj", "every vertex NaN", all_nan + "f 1 2 3\n", kOnlyError});
    cases.push_back({"NaN", "ply", "vertex 0 x NaN", ply_binary_cube(nan), kOnlyRepair});
    cases.push_back({"NaN", "ply", "vertex 0 x inf", ply_binary_cube(inf), kOnlyRepair});
    cases.push_back({"NaN", "stl", "first x NaN", stl_binary_cube(12, nan), kOnlyRepair});
    cases.push_back({"NaN", "stl", "first x -inf", stl_binary_cube(12, -inf), kOnlyRepair});
    for (bool glb : {false, true}) {
        std::vector<float> positions = kTwoTriangles;
        positions[4] = nan;
        Json doc = two_triangle_document(positions, {}, glb);
        cases.push_back({"NaN", glb ? "glb" : "gltf", "one triangle's vertex NaN", glb ? glb_of(doc) : doc.dump(), kErrorOrRepair});
        positions.assign(kTwoTriangles.size(), inf);
        doc = two_triangle_document(positions, {}, glb);
        cases.push_back({"NaN", glb ? "glb" : "gltf", "every position inf", glb ? glb_of(doc) : doc.dump(), kOnlyError});
    }
    const std::vector<uint8_t> cube = format_test::cube_file();
    cases.push_back({"NaN", "emesh", "vertex position NaN", emesh_payload_edit(cube, emesh::kTagVertices, 4, nan), kOnlyError});
    cases.push_back({"NaN", "emesh", "vertex normal inf", emesh_payload_edit(cube, emesh::kTagVertices, 12, inf), kOnlyError});
    cases.push_back({"NaN", "emesh", "EVO position NaN", emesh_payload_edit(cube, emesh::kTagEvos, 36, nan), kOnlyError});
    cases.push_back({"NaN", "emesh", "header bbox NaN", emesh_header_edit(cube, offsetof(emesh::Header, bbox_min), nan), kOnlyError});
    cases.push_back({"NaN", "emesh", "header radius inf", emesh_header_edit(cube, offsetof(emesh::Header, radius), inf), kOnlyError});
    cases.push_back({"NaN", "emesh", "seed barycentric NaN", as_string(cube_with_seeds({3, 1, {nan, 0.3f, 0.5f}, 0.5f})), kOnlyError});
}

void add_node_cycles(std::vector<Case>& cases) {
    for (bool glb : {false, true}) {
        const std::string format = glb ? "glb" : "gltf";
        const auto add = [&](const std::string& name, const Json& nodes, const Json& scene_nodes,
                             const std::vector<Outcome>& allowed) {
            Json doc = two_triangle_document(kTwoTriangles, {}, glb);
            doc["nodes"] = nodes;
            doc["scenes"][0]["nodes"] = scene_nodes;
            cases.push_back({"node cycles", format, name, glb ? glb_of(doc) : doc.dump(), allowed});
        };
        add("node its own child", Json::array({{{"mesh", 0}, {"children", {0}}}}), {0}, kOnlyError);
        add("two nodes, each the other's child",
            Json::array({{{"children", {1}}}, {{"mesh", 0}, {"children", {0}}}}), {0}, kOnlyError);
        add("cycle of three", Json::array({{{"children", {1}}}, {{"children", {2}}}, {{"mesh", 0}, {"children", {0}}}}), {0},
            kOnlyError);
        add("cycle below a root", Json::array({{{"children", {1}}}, {{"mesh", 0}, {"children", {2}}}, {{"children", {1}}}}),
            {0}, kOnlyError);
        add("child index 5 of 2", Json::array({{{"children", {5}}}, {{"mesh", 0}}}), {0}, kOnlyError);
        // Not cycles, but what a recursive walker dies of: a chain 100,000 nodes deep.
        Json chain = Json::array();
        const int depth = 100000;
        for (int i = 0; i < depth; ++i) {
            Json node = Json::object();
            if (i + 1 < depth) node["children"] = {i + 1};
            else node["mesh"] = 0;
            chain.push_back(node);
        }
        add("chain 100,000 nodes deep (no cycle)", chain, {0}, {Outcome::clean_error, Outcome::accepted});
    }
}

void add_empty(std::vector<Case>& cases) {
    for (const char* format : {"emesh", "obj", "ply", "off", "stl", "gltf", "glb"})
        cases.push_back({"empty", format, "zero bytes", "", kOnlyError});
    cases.push_back({"empty", "obj", "whitespace only", " \n\t\n\r\n", kOnlyError});
    cases.push_back({"empty", "obj", "comments only", "# nothing\n# here\n", kOnlyError});
    cases.push_back({"empty", "obj", "vertices, no faces", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", kOnlyError});
    cases.push_back({"empty", "ply", "no elements", "ply\nformat ascii 1.0\nend_header\n", kOnlyError});
    cases.push_back({"empty", "ply", "0 vertices, 0 faces", ply_binary_cube(-1, 0, "binary_little_endian 1.0", "0", "0").substr(0, ply_header("binary_little_endian 1.0", "0", "0").size()), kOnlyError});
    cases.push_back({"empty", "off", "header only", "OFF\n0 0 0\n", kOnlyError});
    cases.push_back({"empty", "stl", "binary, 0 triangles", stl_binary_cube(0).substr(0, 84), kOnlyError});
    cases.push_back({"empty", "stl", "ascii, no facets", "solid empty\nendsolid empty\n", kOnlyError});
    cases.push_back({"empty", "gltf", "{}", "{}", kOnlyError});
    cases.push_back({"empty", "gltf", "asset only", R"({"asset":{"version":"2.0"}})", kOnlyError});
    cases.push_back({"empty", "gltf", "a mesh with no primitives",
                     R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})", kOnlyError});
    cases.push_back({"empty", "glb", "header only", glb_seed().substr(0, 12), kOnlyError});
    cases.push_back({"empty", "emesh", "header only", as_string(format_test::cube_file()).substr(0, 128), kOnlyError});
}

}  // namespace

const std::vector<std::string> kKinds = {"truncated", "bit-flipped", "bad version", "huge counts",
                                         "out-of-range indices", "NaN", "node cycles", "empty"};

const char* outcome_name(Outcome outcome) {
    switch (outcome) {
    case Outcome::clean_error: return "clean error";
    case Outcome::repaired: return "repaired with a warning";
    case Outcome::accepted: return "accepted";
    }
    return "?";
}

std::vector<Case> generated_cases() {
    std::vector<Case> cases;
    add_truncated(cases);
    add_bit_flipped(cases);
    add_bad_version(cases);
    add_huge_counts(cases);
    add_out_of_range(cases);
    add_nan(cases);
    add_node_cycles(cases);
    add_empty(cases);
    return cases;
}

std::vector<Case> files_under(const std::string& dir) {
    std::vector<Case> cases;
    DIR* folder = opendir(dir.c_str());
    if (!folder) return cases;
    std::vector<std::string> names;
    while (dirent* entry = readdir(folder)) {
        const std::string name = entry->d_name;
        if (name == "." || name == "..") continue;
        names.push_back(name);
    }
    closedir(folder);
    std::sort(names.begin(), names.end());
    for (const std::string& name : names) {
        const std::string path = dir + "/" + name;
        struct stat info;
        if (stat(path.c_str(), &info) != 0) continue;
        if (S_ISDIR(info.st_mode)) {
            for (Case& inner : files_under(path)) cases.push_back(std::move(inner));
            continue;
        }
        const size_t dot = name.rfind('.');
        if (dot == std::string::npos) continue;
        std::string ext = name.substr(dot + 1);
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (ext != "obj" && ext != "ply" && ext != "off" && ext != "stl" && ext != "gltf" && ext != "glb" && ext != "emesh")
            continue;
        // Importers look up external buffers beside the file, so those are read in place; an
        // .emesh is checked from memory like the generated ones.
        if (ext == "emesh") {
            std::ifstream in(path, std::ios::binary);
            cases.push_back({"third-party bad files", ext, path, std::string(std::istreambuf_iterator<char>(in), {}), kAny});
        } else {
            cases.push_back({"third-party bad files", ext, path, "", kAny, path});
        }
    }
    return cases;
}

}  // namespace malformed
