// sample_files.h — small, valid .emesh files built in memory for the format tests.
#pragma once

#include <cstdint>
#include <vector>

#include "emesh.h"

namespace format_test {

// A closed cube: 8 vertices, 12 triangles, 18 edges, outward winding, unit normals, with EVOs
// and a META block, exactly as the writer lays it out.
std::vector<uint8_t> cube_file();

// The same cube, with extra sections appended to the writer's input (for unknown-tag tests).
std::vector<uint8_t> cube_file_with(const std::vector<emesh::SectionSource>& extra);

// Bytes copied into 8-byte aligned storage, as a mapping would give them.
struct AlignedBytes {
    explicit AlignedBytes(const std::vector<uint8_t>& bytes, size_t size);
    explicit AlignedBytes(const std::vector<uint8_t>& bytes) : AlignedBytes(bytes, bytes.size()) {}
    const uint8_t* data() const { return reinterpret_cast<const uint8_t*>(storage.data()); }
    uint8_t* data() { return reinterpret_cast<uint8_t*>(storage.data()); }
    size_t size;
    std::vector<uint64_t> storage;
};

// Rewrites the table hash after a test edits the table on purpose.
void rehash_table(std::vector<uint8_t>& bytes);

}  // namespace format_test
