#include "edge_smoothed_normals.h"

#include <array>
#include <cmath>

namespace inkfin {
namespace {

using Vec = std::array<float, 3>;

// Unit, or zero where the parts cancel (encode_octahedral then gives +Z).
Vec unit(const Vec& v) {
    const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(len > 0.0f)) return {0.0f, 0.0f, 0.0f};
    return {v[0] / len, v[1] / len, v[2] / len};
}

}  // namespace

std::vector<uint32_t> edge_smoothed_normals(const emesh::View& view) {
    const size_t levels = view.smoothed_levels(), drawn = view.drawn_vertex_count();
    const size_t nv = view.vertices.size, ne = view.edges.size;
    std::vector<uint32_t> out;
    if (levels == 0) return out;
    out.resize(levels * ne);
    std::vector<Vec> welded(nv);
    for (size_t level = 0; level < levels; ++level) {
        const uint32_t* words = view.smoothed_normals.data + level * drawn;
        welded.assign(nv, Vec{0.0f, 0.0f, 0.0f});
        for (size_t i = 0; i < drawn; ++i) {
            float n[3];
            emesh::decode_octahedral(words[i], n);
            Vec& sum = welded[view.render_map.data ? view.render_map.data[i] : i];  // RMAP < VERT.count: open() checked
            for (int c = 0; c < 3; ++c) sum[size_t(c)] += n[c];
        }
        for (Vec& v : welded) v = unit(v);
        for (size_t e = 0; e < ne; ++e) {
            const Vec& a = welded[view.edges.data[e].v0];
            const Vec& b = welded[view.edges.data[e].v1];
            const Vec n = unit({a[0] + b[0], a[1] + b[1], a[2] + b[2]});
            out[level * ne + e] = emesh::encode_octahedral(n.data());
        }
    }
    return out;
}

}  // namespace inkfin
