// sample_files.cpp — a cube built by hand, so format tests do not depend on the converter.
#include "sample_files.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <map>
#include <string>
#include <utility>

namespace format_test {
namespace {

struct CubeData {
    std::vector<emesh::Vertex> vertices;
    std::vector<emesh::Triangle> triangles;
    std::vector<emesh::Edge> edges;
    std::vector<emesh::Evo> evos;
    std::string meta = "{\"generator\":\"format_test\"}";
};

CubeData make_cube() {
    CubeData c;
    for (int i = 0; i < 8; ++i) {
        emesh::Vertex v{};
        const float p[3] = {i & 1 ? 1.f : -1.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f};
        const float inv = 1.0f / std::sqrt(3.0f);
        for (int a = 0; a < 3; ++a) {
            v.position[a] = p[a];
            v.normal[a] = p[a] * inv;
        }
        c.vertices.push_back(v);
    }
    // Outward-wound quads of the cube, as corner indices (bit 0 = x, bit 1 = y, bit 2 = z).
    const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        c.triangles.push_back({{q[0], q[1], q[2]}});
        c.triangles.push_back({{q[0], q[2], q[3]}});
    }
    std::map<std::pair<uint32_t, uint32_t>, size_t> index;
    for (uint32_t t = 0; t < c.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = c.triangles[t].v[k], b = c.triangles[t].v[(k + 1) % 3], o = c.triangles[t].v[(k + 2) % 3];
            auto key = std::make_pair(std::min(a, b), std::max(a, b));
            auto it = index.find(key);
            if (it == index.end()) {
                index[key] = c.edges.size();
                c.edges.push_back({a, b, o, emesh::kNoIndex, t, emesh::kNoIndex, emesh::kEdgeBoundary | emesh::kEdgeAlwaysDraw, 1});
            } else {
                emesh::Edge& e = c.edges[it->second];
                e.v3 = o;
                e.f1 = t;
                e.face_count = 2;
                e.flags = 0;
            }
        }
    // SPEC.md: edges sorted by (smaller endpoint, larger endpoint). (The golden file, written
    // from this sample before the validator checked the order, keeps them in first-seen order.)
    std::sort(c.edges.begin(), c.edges.end(), [](const emesh::Edge& a, const emesh::Edge& b) {
        return std::make_pair(std::min(a.v0, a.v1), std::max(a.v0, a.v1)) <
               std::make_pair(std::min(b.v0, b.v1), std::max(b.v0, b.v1));
    });
    for (const emesh::Edge& e : c.edges) {
        emesh::Evo o;
        std::memcpy(o.v0, c.vertices[e.v0].position, 12);
        std::memcpy(o.v1, c.vertices[e.v1].position, 12);
        std::memcpy(o.v2, c.vertices[e.v2].position, 12);
        std::memcpy(o.v3, c.vertices[e.v3].position, 12);
        std::memcpy(o.n0, c.vertices[e.v0].normal, 12);
        std::memcpy(o.n1, c.vertices[e.v1].normal, 12);
        c.evos.push_back(o);
    }
    return c;
}

}  // namespace

std::vector<uint8_t> cube_file_with(const std::vector<emesh::SectionSource>& extra) {
    static const CubeData cube = make_cube();
    emesh::WriteInput in;
    in.sections = {
        {emesh::kTagVertices, sizeof(emesh::Vertex), cube.vertices.size(), cube.vertices.data()},
        {emesh::kTagTriangles, sizeof(emesh::Triangle), cube.triangles.size(), cube.triangles.data()},
        {emesh::kTagEdges, sizeof(emesh::Edge), cube.edges.size(), cube.edges.data()},
        {emesh::kTagEvos, sizeof(emesh::Evo), cube.evos.size(), cube.evos.data()},
        {emesh::kTagMetadata, 1, cube.meta.size(), cube.meta.data()},
    };
    in.sections.insert(in.sections.end(), extra.begin(), extra.end());
    emesh::compute_bounds({cube.vertices.data(), cube.vertices.size()}, in.bbox_min, in.bbox_max, in.radius);
    return emesh::serialize(in);
}

std::vector<uint8_t> cube_file() { return cube_file_with({}); }

AlignedBytes::AlignedBytes(const std::vector<uint8_t>& bytes, size_t n) : size(n), storage((n + 7) / 8 + 1, 0) {
    std::memcpy(storage.data(), bytes.data(), n);
}

void rehash_table(std::vector<uint8_t>& bytes) {
    const uint64_t hash = emesh::header_table_hash(bytes.data());
    std::memcpy(bytes.data() + offsetof(emesh::Header, table_hash), &hash, sizeof hash);
}

}  // namespace format_test
