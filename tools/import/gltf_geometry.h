// gltf_geometry.h — a glTF mesh decoded into triangles in its own space, and how one instance
// of it (a node showing it) lands in the PolygonSoup.
//
// A mesh is decoded once and placed once per node that shows it, so a Draco stream or a large
// accessor shared by many nodes is read a single time.
#pragma once

#include <cstdint>
#include <vector>

#include "gltf_transform.h"
#include "polygon_soup.h"

namespace inkbake {
namespace gltf {

struct PrimitiveGeometry {
    std::vector<Vec3f> positions;
    std::vector<Vec3f> normals;       // empty, or one per position
    std::vector<uint32_t> triangles;  // three indices into positions per triangle, glTF winding
    // Read only from a file with skins, morph targets or clips (decode_mesh's `animation`):
    // JOINTS_n and WEIGHTS_n of every set n, 4 per set and position, position by position
    // (position p's are [p * 4 * influence_sets, ...)); and per morph target its POSITION and
    // NORMAL deltas, each empty or one per position.
    size_t influence_sets = 0;
    std::vector<uint32_t> joints;
    std::vector<float> weights;
    std::vector<std::vector<Vec3f>> target_positions, target_normals;
};

struct MeshGeometry {
    std::vector<PrimitiveGeometry> primitives;  // only those that have triangles
};

// What placing instances adds to a soup, to check it fits the soup's 32-bit indices (and to
// reserve it) before anything is added.
struct SoupGrowth {
    uint64_t positions = 0, normals = 0, corners = 0, polygons = 0;
    void add(const MeshGeometry& mesh);
};

// Null when it fits; else an error naming the limit that would be passed.
ImportError check_fits(const PolygonSoup& soup, const SoupGrowth& growth);
void reserve(PolygonSoup& soup, const SoupGrowth& growth);

// Transforms positions (and given normals, by the inverse transpose) to world space and adds
// one triangle per mesh triangle. A mirroring transform reverses each triangle's corners so
// faces keep facing outward.
void append_instance(const MeshGeometry& mesh, const Mat4& world, PolygonSoup& soup);

}  // namespace gltf
}  // namespace inkbake
