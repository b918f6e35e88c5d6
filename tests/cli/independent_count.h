// independent_count.h — the counting rules of docs/conventions.md, applied straight to an OBJ or
// ASCII PLY file by a deliberately simple parser that shares no code with inkbake. The CLI tests
// compare `emesh info` against it.
#pragma once

#include <cstdint>
#include <string>

namespace cli_test {

struct MeshCounts {
    uint64_t vertices = 0;           // welded positions used by a kept triangle
    uint64_t triangles = 0;          // kept triangles (n-2 per polygon, minus repeated-vertex ones)
    uint64_t edges = 0;              // unique unordered vertex pairs of kept triangles
    uint64_t boundary_edges = 0;     // used by one kept triangle
    uint64_t nonmanifold_edges = 0;  // used by more than two
};

// Returns false (with `error`) for a format it does not handle.
bool count_mesh_file(const std::string& path, MeshCounts& counts, std::string& error);

}  // namespace cli_test
