#include "soup_builders.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bake_test {

using inkbake::Vec3f;

inkbake::PolygonSoup soup(const std::vector<Vec3f>& positions, const std::vector<std::vector<uint32_t>>& polygons) {
    inkbake::PolygonSoup s;
    s.positions = positions;
    for (const auto& p : polygons) s.add_polygon(p.data(), nullptr, p.size());
    return s;
}

namespace {
std::vector<Vec3f> cube_corners() {
    std::vector<Vec3f> p;
    for (int i = 0; i < 8; ++i) p.push_back({i & 1 ? 1.f : -1.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f});
    return p;
}
const std::vector<std::vector<uint32_t>> kCubeQuads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
}  // namespace

inkbake::PolygonSoup cube_quads() { return soup(cube_corners(), kCubeQuads); }

inkbake::PolygonSoup cube_split_faces() {
    const std::vector<Vec3f> c = cube_corners();
    std::vector<Vec3f> positions;
    std::vector<std::vector<uint32_t>> tris;
    for (const auto& q : kCubeQuads) {
        const uint32_t base = uint32_t(positions.size());
        for (uint32_t k : q) positions.push_back(c[k]);
        tris.push_back({base, base + 1, base + 2});
        tris.push_back({base, base + 2, base + 3});
    }
    return soup(positions, tris);
}

inkbake::PolygonSoup tetrahedron() {
    return soup({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
}

inkbake::PolygonSoup grid(int nx, int ny) {
    std::vector<Vec3f> p;
    std::vector<std::vector<uint32_t>> quads;
    for (int y = 0; y <= ny; ++y)
        for (int x = 0; x <= nx; ++x) p.push_back({float(x), float(y), 0.f});
    for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
            const uint32_t a = uint32_t(y * (nx + 1) + x);
            quads.push_back({a, a + 1, a + uint32_t(nx) + 2, a + uint32_t(nx) + 1});
        }
    return soup(p, quads);
}

inkbake::PolygonSoup uv_sphere(int rings, int segments) {
    std::vector<Vec3f> p;
    std::vector<std::vector<uint32_t>> faces;
    p.push_back({0, 1, 0});
    for (int r = 1; r < rings; ++r) {
        const double th = M_PI * r / rings;
        for (int s = 0; s < segments; ++s) {
            const double ph = 2 * M_PI * s / segments;
            p.push_back({float(std::sin(th) * std::cos(ph)), float(std::cos(th)), float(-std::sin(th) * std::sin(ph))});
        }
    }
    p.push_back({0, -1, 0});
    const uint32_t south = uint32_t(p.size() - 1);
    auto ring = [&](int r, int s) { return uint32_t(1 + (r - 1) * segments + (s % segments)); };
    for (int s = 0; s < segments; ++s) faces.push_back({0, ring(1, s), ring(1, s + 1)});
    for (int r = 1; r + 1 < rings; ++r)
        for (int s = 0; s < segments; ++s) faces.push_back({ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s + 1)});
    for (int s = 0; s < segments; ++s) faces.push_back({south, ring(rings - 1, s + 1), ring(rings - 1, s)});
    return soup(p, faces);
}

inkbake::PolygonSoup cube_quads_with_face_normals() {
    inkbake::PolygonSoup s;
    s.positions = cube_corners();
    // The outward normal of each of kCubeQuads, read off its corners: the first quad's corners
    // all have bit 2 clear (z = -1), and so on.
    s.normals = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}};
    for (uint32_t f = 0; f < kCubeQuads.size(); ++f) {
        const uint32_t n[4] = {f, f, f, f};
        s.add_polygon(kCubeQuads[f].data(), n, 4);
    }
    return s;
}

inkbake::PolygonSoup cylinder(int segments, bool with_normals) {
    inkbake::PolygonSoup s;
    const uint32_t n = uint32_t(segments);
    for (int ring = 0; ring < 2; ++ring)
        for (int i = 0; i < segments; ++i) {
            const double a = 2 * M_PI * i / segments;
            s.positions.push_back({float(std::cos(a)), ring ? 1.f : -1.f, float(std::sin(a))});
            if (ring == 0) s.normals.push_back({float(std::cos(a)), 0.f, float(std::sin(a))});
        }
    s.positions.push_back({0, -1, 0});
    s.positions.push_back({0, 1, 0});
    s.normals.push_back({0, -1, 0});
    s.normals.push_back({0, 1, 0});
    const uint32_t bottom = 2 * n, top = 2 * n + 1;
    for (uint32_t i = 0; i < n; ++i) {
        const uint32_t j = (i + 1) % n;
        const uint32_t side[4] = {i, n + i, n + j, j};
        const uint32_t side_normals[4] = {i, i, j, j};
        s.add_polygon(side, with_normals ? side_normals : nullptr, 4);
        const uint32_t low[3] = {bottom, i, j}, low_normals[3] = {n, n, n};
        s.add_polygon(low, with_normals ? low_normals : nullptr, 3);
        const uint32_t high[3] = {top, n + j, n + i}, high_normals[3] = {n + 1, n + 1, n + 1};
        s.add_polygon(high, with_normals ? high_normals : nullptr, 3);
    }
    if (!with_normals) s.normals.clear();
    return s;
}

Vec3f cube_face_normal(const inkbake::BakedMesh& m, const emesh::Triangle& t) {
    float n[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
        const float c = m.vertices[t.v[0]].position[a];
        if (m.vertices[t.v[1]].position[a] == c && m.vertices[t.v[2]].position[a] == c) n[a] = c > 0 ? 1.f : -1.f;
    }
    return {n[0], n[1], n[2]};
}

inkbake::BakedMesh bake_ok(inkbake::PolygonSoup s, const inkbake::BakeOptions& options) {
    inkbake::BakedMesh m;
    inkbake::BakeError e = inkbake::bake(std::move(s), options, m);
    EXPECT_FALSE(e) << e.message;
    return m;
}

double signed_volume(const inkbake::BakedMesh& m) {
    double v = 0;
    for (const auto& t : m.triangles) {
        const float* a = m.vertices[t.v[0]].position;
        const float* b = m.vertices[t.v[1]].position;
        const float* c = m.vertices[t.v[2]].position;
        v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
    return v / 6;
}

}  // namespace bake_test
