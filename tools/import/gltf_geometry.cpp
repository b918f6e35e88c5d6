// gltf_geometry.cpp — placing decoded meshes into the soup.
#include "gltf_geometry.h"

#include <utility>

#include "file_bytes.h"

namespace inkbake {
namespace gltf {

void SoupGrowth::add(const MeshGeometry& mesh) {
    for (const PrimitiveGeometry& primitive : mesh.primitives) {
        positions += primitive.positions.size();
        normals += primitive.normals.size();
        corners += primitive.triangles.size();
        polygons += primitive.triangles.size() / 3;
    }
}

ImportError check_fits(const PolygonSoup& soup, const SoupGrowth& growth) {
    // Corners index positions and normals with uint32_t, and kNoNormal (2^32 - 1) is taken;
    // face_offsets holds corner counts in uint32_t too.
    constexpr uint64_t kMaxEntries = kNoNormal;
    auto too_many = [&](uint64_t existing, uint64_t added) {
        return added > kMaxEntries || existing > kMaxEntries - added;
    };
    if (too_many(soup.positions.size(), growth.positions) ||
        too_many(soup.normals.size(), growth.normals) ||
        too_many(soup.corner_position.size(), growth.corners)) {
        return invalid_input("the scene has " + std::to_string(growth.positions) +
                             " vertices and " + std::to_string(growth.corners / 3) +
                             " triangles, more than 32-bit indices can address");
    }
    return {};
}

void reserve(PolygonSoup& soup, const SoupGrowth& growth) {
    soup.positions.reserve(soup.positions.size() + growth.positions);
    soup.normals.reserve(soup.normals.size() + growth.normals);
    soup.corner_position.reserve(soup.corner_position.size() + growth.corners);
    soup.face_offsets.reserve(soup.face_offsets.size() + growth.polygons);
    if (growth.normals > 0 || !soup.corner_normal.empty()) {
        soup.corner_normal.reserve(soup.corner_position.size() + growth.corners);
    }
}

void append_instance(const MeshGeometry& mesh, const Mat4& world, PolygonSoup& soup) {
    const NormalMatrix to_world_normal = normal_matrix(world);
    const bool mirrored = linear_determinant(world) < 0.0;
    for (const PrimitiveGeometry& primitive : mesh.primitives) {
        // check_fits ran before, so these bases and every base + index fit in uint32_t.
        const auto position_base = static_cast<uint32_t>(soup.positions.size());
        const auto normal_base = static_cast<uint32_t>(soup.normals.size());
        for (const Vec3f& p : primitive.positions) {
            soup.positions.push_back(transform_point(world, p));
        }
        for (const Vec3f& n : primitive.normals) {
            soup.normals.push_back(transform_normal(to_world_normal, n));
        }
        const bool has_normals = !primitive.normals.empty();
        const std::vector<uint32_t>& corners = primitive.triangles;
        for (size_t t = 0; t + 2 < corners.size(); t += 3) {
            uint32_t a = corners[t], b = corners[t + 1], c = corners[t + 2];
            if (mirrored) std::swap(b, c);
            const uint32_t positions[3] = {position_base + a, position_base + b, position_base + c};
            const uint32_t normals[3] = {normal_base + a, normal_base + b, normal_base + c};
            soup.add_polygon(positions, has_normals ? normals : nullptr, 3);
        }
    }
}

}  // namespace gltf
}  // namespace inkbake
