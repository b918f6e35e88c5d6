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

const CubeData& cube_data() {
    static const CubeData cube = make_cube();
    return cube;
}

// The axis across which all of a triangle's corners lie on one face of the cube, and the side.
void face_of(const CubeData& c, const emesh::Triangle& t, int& axis, float& side) {
    for (axis = 0; axis < 3; ++axis) {
        side = c.vertices[t.v[0]].position[axis];
        if (c.vertices[t.v[1]].position[axis] == side && c.vertices[t.v[2]].position[axis] == side) return;
    }
    axis = -1;  // not a face of the cube: make_cube() makes none
}

SplitCube make_split_cube() {
    const CubeData& c = cube_data();
    SplitCube s;
    for (uint32_t v = 0; v < c.vertices.size(); ++v)
        for (int a = 0; a < 3; ++a) {
            emesh::Vertex r{};
            std::memcpy(r.position, c.vertices[v].position, 12);
            r.normal[a] = c.vertices[v].position[a];  // the face across axis a lies at +-1
            s.render_vertices.push_back(r);
            s.render_map.push_back(v);
        }
    for (const emesh::Triangle& t : c.triangles) {
        int axis;
        float side;
        face_of(c, t, axis, side);
        s.render_triangles.push_back({{3 * t.v[0] + uint32_t(axis), 3 * t.v[1] + uint32_t(axis), 3 * t.v[2] + uint32_t(axis)}});
    }
    return s;
}

// The cube's edges with CREASE where the two faces lie on different sides of the cube.
std::vector<emesh::Edge> crease_edges() {
    const CubeData& c = cube_data();
    std::vector<emesh::Edge> edges = c.edges;
    for (emesh::Edge& e : edges) {
        int a0, a1;
        float s0, s1;
        face_of(c, c.triangles[e.f0], a0, s0);
        face_of(c, c.triangles[e.f1], a1, s1);
        if (a0 != a1 || s0 != s1) e.flags |= emesh::kEdgeCrease;
    }
    return edges;
}

}  // namespace

emesh::WriteInput cube_input(const std::vector<emesh::SectionSource>& extra) {
    const CubeData& cube = cube_data();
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
    return in;
}

std::vector<uint8_t> cube_file_with(const std::vector<emesh::SectionSource>& extra) {
    return emesh::serialize(cube_input(extra));
}

const SplitCube& split_cube() {
    static const SplitCube split = make_split_cube();
    return split;
}

emesh::WriteInput split_cube_input() {
    static const std::vector<emesh::Edge> edges = crease_edges();
    static const std::string meta = R"({"generator":"format_test","options":{"crease_angle":40,"crease_min_run":0.25}})";
    emesh::WriteInput in = cube_input();
    for (emesh::SectionSource& s : in.sections) {
        if (s.tag == emesh::kTagEdges) s.data = edges.data();
        if (s.tag == emesh::kTagMetadata) s.data = meta.data(), s.count = meta.size();
    }
    const SplitCube& split = split_cube();
    in.render_vertices = {split.render_vertices.data(), split.render_vertices.size()};
    in.render_map = {split.render_map.data(), split.render_map.size()};
    in.render_triangles = {split.render_triangles.data(), split.render_triangles.size()};
    return in;
}

std::vector<uint8_t> split_cube_file() { return emesh::serialize(split_cube_input()); }

std::vector<uint8_t> cube_file() { return cube_file_with({}); }

AlignedBytes::AlignedBytes(const std::vector<uint8_t>& bytes, size_t n) : size(n), storage((n + 7) / 8 + 1, 0) {
    std::memcpy(storage.data(), bytes.data(), n);
}

emesh::Error open_bytes(const std::vector<uint8_t>& bytes) {
    AlignedBytes a(bytes);
    emesh::View view;
    return emesh::open(a.data(), a.size, view);
}

std::vector<emesh::Error> validate_bytes(const std::vector<uint8_t>& bytes) {
    AlignedBytes a(bytes);
    return emesh::validate(a.data(), a.size);
}

std::string listing(const std::vector<emesh::Error>& problems) {
    std::string out;
    for (const emesh::Error& e : problems) out += std::string("  ") + emesh::error_code_name(e.code) + ": " + e.message + "\n";
    return out;
}

void rehash_table(std::vector<uint8_t>& bytes) {
    const uint64_t hash = emesh::header_table_hash(bytes.data());
    std::memcpy(bytes.data() + offsetof(emesh::Header, table_hash), &hash, sizeof hash);
}

}  // namespace format_test
