// sample_files.h — small, valid .emesh files built in memory for the format tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emesh.h"

namespace format_test {

// A closed cube: 8 vertices, 12 triangles, 18 edges, outward winding, unit normals, with EVOs
// and a META block, exactly as the writer lays it out.
std::vector<uint8_t> cube_file();

// The same cube, with extra sections appended to the writer's input (for unknown-tag tests).
std::vector<uint8_t> cube_file_with(const std::vector<emesh::SectionSource>& extra);
// The writer's input for cube_file_with(extra); it points into data that lives as long as the
// program.
emesh::WriteInput cube_input(const std::vector<emesh::SectionSource>& extra = {});

// The cube's normals split (1.2 render sections): each of the 8 corners touches one face per
// axis, so it becomes 3 render vertices, render vertex 3 v + a with corner v's position and the
// normal of its face across axis a; RTRI gives every triangle its face's three.
struct SplitCube {
    std::vector<emesh::Vertex> render_vertices;    // 24
    std::vector<uint32_t> render_map;              // 0, 0, 0, 1, 1, 1, ...
    std::vector<emesh::Triangle> render_triangles; // 12
};
const SplitCube& split_cube();
// cube_file() with split_cube()'s sections, written through WriteInput's render spans, CREASE on
// the 12 cube edges (the hard normal edges) and META naming crease_angle and crease_min_run: a
// valid 1.2 file.
emesh::WriteInput split_cube_input();
std::vector<uint8_t> split_cube_file();

// Bytes copied into 8-byte aligned storage, as a mapping would give them.
struct AlignedBytes {
    explicit AlignedBytes(const std::vector<uint8_t>& bytes, size_t size);
    explicit AlignedBytes(const std::vector<uint8_t>& bytes) : AlignedBytes(bytes, bytes.size()) {}
    const uint8_t* data() const { return reinterpret_cast<const uint8_t*>(storage.data()); }
    uint8_t* data() { return reinterpret_cast<uint8_t*>(storage.data()); }
    size_t size;
    std::vector<uint64_t> storage;
};

// open() and validate() on a copy of `bytes` in aligned storage.
emesh::Error open_bytes(const std::vector<uint8_t>& bytes);
std::vector<emesh::Error> validate_bytes(const std::vector<uint8_t>& bytes);
// One "  name: message" line per problem, for test failure output.
std::string listing(const std::vector<emesh::Error>& problems);

// Rewrites the table hash after a test edits the table on purpose.
void rehash_table(std::vector<uint8_t>& bytes);

}  // namespace format_test
