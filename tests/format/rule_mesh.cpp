// rule_mesh.cpp — the validator tests' mesh, and EDGE derived from TRIS independently of both
// the bake (tools/bake/topology.cpp) and the validator (format/validate_topology.cpp).
#include "rule_mesh.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <map>
#include <utility>

namespace format_test {
namespace {

emesh::Vertex vertex(float x, float y, float z, float nx, float ny, float nz) {
    const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
    return {{x, y, z}, {nx / len, ny / len, nz / len}};
}

// A unit tangent direction for the normal: the normal crossed with the axis least along it.
emesh::FieldSample tangent_sample(const emesh::Vertex& v) {
    const float* n = v.normal;
    const float ax = std::fabs(n[0]), ay = std::fabs(n[1]), az = std::fabs(n[2]);
    const float axis[3] = {ax <= ay && ax <= az ? 1.f : 0.f, ay < ax && ay <= az ? 1.f : 0.f, az < ax && az < ay ? 1.f : 0.f};
    float d[3] = {n[1] * axis[2] - n[2] * axis[1], n[2] * axis[0] - n[0] * axis[2], n[0] * axis[1] - n[1] * axis[0]};
    const float l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (float& c : d) c /= l;
    emesh::FieldSample f;
    std::memcpy(f.direction, d, 12);
    f.principal[0] = n[1] * d[2] - n[2] * d[1];
    f.principal[1] = n[2] * d[0] - n[0] * d[2];
    f.principal[2] = n[0] * d[1] - n[1] * d[0];
    f.k1 = 0.5f;
    f.k2 = -0.25f;
    return f;
}

}  // namespace

RuleMesh rule_mesh() {
    RuleMesh m;
    for (int i = 0; i < 8; ++i) {
        const float x = i & 1 ? 1.f : -1.f, y = i & 2 ? 1.f : -1.f, z = i & 4 ? 1.f : -1.f;
        m.vertices.push_back(vertex(x, y, z, x, y, z));
    }
    m.vertices.push_back(vertex(0, 3, -1, 0, 1, 0));                     // 8: the fin's tip
    m.vertices.push_back(vertex(0, 0, 5, 0, 0, 1));                      // 9..12: the twisted pair
    m.vertices.push_back(vertex(1, 0, 5, 0, 0, 1));
    m.vertices.push_back(vertex(0, 1, 5, 0, 0, 1));
    m.vertices.push_back(vertex(0, -1, 5, 0, 0, 1));
    const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back({{q[0], q[1], q[2]}});
        m.triangles.push_back({{q[0], q[2], q[3]}});
    }
    m.triangles.push_back({{2, 3, 8}});    // a third face on the cube edge (2, 3)
    m.triangles.push_back({{9, 10, 11}});  // both run 9 -> 10: an INCONSISTENT edge
    m.triangles.push_back({{9, 10, 12}});
    for (const emesh::Vertex& v : m.vertices) m.field.push_back(tangent_sample(v));
    m.seeds = {{0, 2, {1, 0, 0}, 0.25f}, {12, 0, {0.25f, 0.25f, 0.5f}, 0.0f}, {14, 1, {0.5f, 0.5f, 0}, 0.75f}};
    m.meta = R"({"generator":"inkbake 0.1.0","source":"rule_mesh.obj","options":{"weld":0,"up":"y",)"
             R"("crease_angle":30,"fix_orientation":false,"field":{"symmetry":4,"smoothing":0.5},"marks":3},)"
             R"("stats":{"vertices":13,"triangles":15,"seed_spacing":0.5}})";
    return m;
}

void add_flat_render_split(RuleMesh& m) {
    using Bits = std::array<uint32_t, 3>;
    const size_t nv = m.vertices.size();
    std::vector<std::vector<Bits>> normals(nv);  // per welded vertex, its distinct render normals
    std::vector<std::array<uint32_t, 3>> local(m.triangles.size());  // each corner's place in its list
    auto place = [&](uint32_t v, const float n[3]) {
        Bits bits;
        std::memcpy(bits.data(), n, 12);
        auto& list = normals[v];
        for (size_t k = 0; k < list.size(); ++k)
            if (list[k] == bits) return uint32_t(k);
        list.push_back(bits);
        return uint32_t(list.size() - 1);
    };
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        const uint32_t* v = m.triangles[t].v;
        const float* p[3] = {m.vertices[v[0]].position, m.vertices[v[1]].position, m.vertices[v[2]].position};
        double e1[3], e2[3];
        for (int a = 0; a < 3; ++a) e1[a] = double(p[1][a]) - p[0][a], e2[a] = double(p[2][a]) - p[0][a];
        const double c[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
        const double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        for (int k = 0; k < 3; ++k) {
            float n[3];
            // + 0: a -0 from the cross product would split a flat face's two triangles apart.
            for (int a = 0; a < 3; ++a) n[a] = len > 0 ? float(c[a] / len) + 0.0f : m.vertices[v[k]].normal[a];
            local[t][k] = place(v[k], n);
        }
    }
    for (uint32_t v = 0; v < nv; ++v)
        if (normals[v].empty()) place(v, m.vertices[v].normal);
    std::vector<uint32_t> first(nv + 1, 0);
    m.render_vertices.clear(), m.render_map.clear(), m.render_triangles.clear();
    for (uint32_t v = 0; v < nv; ++v) {
        first[v + 1] = first[v] + uint32_t(normals[v].size());
        for (const Bits& bits : normals[v]) {
            emesh::Vertex r;
            std::memcpy(r.position, m.vertices[v].position, 12);
            std::memcpy(r.normal, bits.data(), 12);
            m.render_vertices.push_back(r);
            m.render_map.push_back(v);
        }
    }
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        const uint32_t* v = m.triangles[t].v;
        m.render_triangles.push_back({{first[v[0]] + local[t][0], first[v[1]] + local[t][1], first[v[2]] + local[t][2]}});
    }
}

std::vector<emesh::Edge> derive_edges(const std::vector<emesh::Triangle>& triangles) {
    struct Side {
        uint32_t face, from, to, opposite;
    };
    std::map<std::pair<uint32_t, uint32_t>, std::vector<Side>> sides;  // ordered by (smaller, larger)
    for (uint32_t t = 0; t < triangles.size(); ++t) {
        const uint32_t* v = triangles[t].v;
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = v[k], b = v[(k + 1) % 3];
            sides[{std::min(a, b), std::max(a, b)}].push_back({t, a, b, v[(k + 2) % 3]});
        }
    }
    std::vector<emesh::Edge> edges;
    for (const auto& [pair, list] : sides) {
        emesh::Edge e{list[0].from, list[0].to, list[0].opposite, emesh::kNoIndex,
                      list[0].face, emesh::kNoIndex, 0, uint32_t(list.size())};
        if (list.size() == 1) e.flags = emesh::kEdgeBoundary | emesh::kEdgeAlwaysDraw;
        if (list.size() >= 2) {
            e.f1 = list[1].face;
            e.v3 = list[1].opposite;
            if (list[1].from == e.v0) e.flags |= emesh::kEdgeInconsistent;
        }
        if (list.size() > 2) e.flags |= emesh::kEdgeNonManifold | emesh::kEdgeAlwaysDraw;
        edges.push_back(e);
    }
    return edges;
}

std::vector<emesh::Evo> derive_evos(const std::vector<emesh::Vertex>& vertices, const std::vector<emesh::Edge>& edges) {
    auto position = [&](uint32_t i, float out[3]) {
        if (i < vertices.size()) std::memcpy(out, vertices[i].position, 12);
        else std::memset(out, 0, 12);
    };
    std::vector<emesh::Evo> evos;
    for (const emesh::Edge& e : edges) {
        emesh::Evo o;
        position(e.v0, o.v0);
        position(e.v1, o.v1);
        position(e.v2, o.v2);
        position(e.flags & emesh::kEdgeAlwaysDraw ? e.v2 : e.v3, o.v3);
        std::memcpy(o.n0, vertices[e.v0].normal, 12);
        std::memcpy(o.n1, vertices[e.v1].normal, 12);
        evos.push_back(o);
    }
    return evos;
}

std::vector<uint8_t> write_rule_mesh(const RuleMesh& m) {
    std::vector<emesh::Edge> edges = derive_edges(m.triangles);
    if (m.edit_edges) m.edit_edges(edges);
    std::vector<emesh::Evo> evos = derive_evos(m.vertices, edges);
    if (m.edit_evos) m.edit_evos(evos);
    emesh::WriteInput in;
    in.sections = {
        {emesh::kTagVertices, sizeof(emesh::Vertex), m.vertices.size(), m.vertices.data()},
        {emesh::kTagTriangles, sizeof(emesh::Triangle), m.triangles.size(), m.triangles.data()},
        {emesh::kTagEdges, sizeof(emesh::Edge), edges.size(), edges.data()},
        {emesh::kTagEvos, sizeof(emesh::Evo), evos.size(), evos.data()},
        {emesh::kTagMetadata, 1, m.meta.size(), m.meta.data()},
    };
    if (!m.field.empty()) in.sections.push_back({emesh::kTagField, sizeof(emesh::FieldSample), m.field.size(), m.field.data()});
    if (!m.seeds.empty()) in.sections.push_back({emesh::kTagSeeds, sizeof(emesh::Seed), m.seeds.size(), m.seeds.data()});
    in.sections.insert(in.sections.end(), m.extra.begin(), m.extra.end());
    in.render_vertices = {m.render_vertices.data(), m.render_vertices.size()};
    in.render_map = {m.render_map.data(), m.render_map.size()};
    in.render_triangles = {m.render_triangles.data(), m.render_triangles.size()};
    if (m.vertices.empty()) {
        std::memset(in.bbox_min, 0, 12), std::memset(in.bbox_max, 0, 12), in.radius = 0;
    } else {
        emesh::compute_bounds({m.vertices.data(), m.vertices.size()}, in.bbox_min, in.bbox_max, in.radius);
    }
    return emesh::serialize(in);
}

void rehash_all(std::vector<uint8_t>& bytes) {
    emesh::Header h;
    std::memcpy(&h, bytes.data(), sizeof h);
    for (uint32_t i = 0; i < h.section_count; ++i) {
        uint8_t* entry = bytes.data() + h.table_offset + uint64_t(i) * h.entry_size;
        emesh::SectionEntry e;
        std::memcpy(&e, entry, sizeof e);
        e.hash = emesh::xxh64(bytes.data() + e.offset, size_t(e.size));
        std::memcpy(entry, &e, sizeof e);
    }
    const uint64_t hash = emesh::header_table_hash(bytes.data());
    std::memcpy(bytes.data() + offsetof(emesh::Header, table_hash), &hash, sizeof hash);
}

}  // namespace format_test
