// bake.h — the whole pipeline from a parsed polygon soup to a mesh ready to write.
#pragma once

#include <functional>
#include <string>

#include "baked_mesh.h"

namespace inkbake {

struct BakeError {
    std::string message;  // empty: success; else "no triangles: ..." and the like (exit 3)
    explicit operator bool() const { return !message.empty(); }
};

// Called at each stage so a terminal can show progress: a name and the fraction done.
using ProgressFn = std::function<void(const char* stage, double fraction)>;

// Weld, (subdivide,) triangulate, drop degenerate triangles, orient, compute normals, build edges
// (the EVOs are derived from them as the file is written), (then curvature and the direction field, and mark seeds, when the options ask).
// Non-finite positions are repaired by dropping them and every polygon that uses them, with a
// warning; a soup with no triangle left is an error. `soup` is consumed: its arrays are freed
// as soon as the bake is done with them.
BakeError bake(PolygonSoup&& soup, const BakeOptions& options, BakedMesh& out, const ProgressFn& progress = {});

// The META section: UTF-8 JSON naming the source, the options, the tool version and the stats.
std::string bake_metadata(const std::string& source_name, const BakeOptions& options, const BakedMesh& mesh);

// Writes the mesh as an .emesh file atomically (see emesh::write_file_atomic).
emesh::Error write_baked(const std::string& path, const BakedMesh& mesh, const std::string& metadata);

}  // namespace inkbake
