#include "test_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <stdexcept>
#include <utility>

namespace inkfin_test {

namespace {

constexpr double kPi = 3.14159265358979323846;

emesh::Vertex make_vertex(double x, double y, double z, double nx, double ny, double nz) {
    emesh::Vertex v{};
    v.position[0] = float(x);
    v.position[1] = float(y);
    v.position[2] = float(z);
    double length = std::sqrt(nx * nx + ny * ny + nz * nz);
    v.normal[0] = float(nx / length);
    v.normal[1] = float(ny / length);
    v.normal[2] = float(nz / length);
    return v;
}

void copy3(float* out, const float* in) {
    out[0] = in[0];
    out[1] = in[1];
    out[2] = in[2];
}

using Point = std::array<double, 3>;
using Face = std::array<uint32_t, 3>;

Point on_sphere(Point p) {
    const double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return {p[0] / length, p[1] / length, p[2] / length};
}

// The icosahedron with its corners on the unit sphere, faces counter-clockwise seen from outside.
std::pair<std::vector<Point>, std::vector<Face>> unit_icosahedron() {
    const double g = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Point> points = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                                 {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    std::vector<Face> faces = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                               {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                               {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    for (auto& p : points) p = on_sphere(p);
    return {points, faces};
}

}  // namespace

TestMesh make_uv_sphere(int segments, int rings) {
    TestMesh mesh;
    // One vertex at each pole, rings - 1 circles between them.
    mesh.vertices.push_back(make_vertex(0, 1, 0, 0, 1, 0));
    for (int ring = 1; ring < rings; ++ring) {
        const double polar = kPi * ring / rings;
        for (int s = 0; s < segments; ++s) {
            const double azimuth = 2.0 * kPi * s / segments;
            const double x = std::sin(polar) * std::sin(azimuth);
            const double y = std::cos(polar);
            const double z = std::sin(polar) * std::cos(azimuth);
            mesh.vertices.push_back(make_vertex(x, y, z, x, y, z));
        }
    }
    mesh.vertices.push_back(make_vertex(0, -1, 0, 0, -1, 0));
    const uint32_t south = uint32_t(mesh.vertices.size() - 1);
    auto ring_vertex = [&](int ring, int s) { return uint32_t(1 + (ring - 1) * segments + (s % segments)); };
    for (int s = 0; s < segments; ++s) {
        // Counter-clockwise seen from outside: the azimuth grows from +Z toward +X.
        mesh.triangles.push_back({{0, ring_vertex(1, s), ring_vertex(1, s + 1)}});
        for (int ring = 1; ring + 1 < rings; ++ring) {
            const uint32_t a = ring_vertex(ring, s), b = ring_vertex(ring, s + 1);
            const uint32_t c = ring_vertex(ring + 1, s), d = ring_vertex(ring + 1, s + 1);
            mesh.triangles.push_back({{a, c, d}});
            mesh.triangles.push_back({{a, d, b}});
        }
        mesh.triangles.push_back({{ring_vertex(rings - 1, s), south, ring_vertex(rings - 1, s + 1)}});
    }
    return mesh;
}

TestMesh make_icosphere(int levels) {
    auto [points, faces] = unit_icosahedron();
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint_of;
        auto midpoint = [&](uint32_t a, uint32_t b) {
            auto key = std::minmax(a, b);
            auto it = midpoint_of.find({key.first, key.second});
            if (it != midpoint_of.end()) return it->second;
            const auto& pa = points[a];
            const auto& pb = points[b];
            points.push_back(on_sphere(Point{pa[0] + pb[0], pa[1] + pb[1], pa[2] + pb[2]}));
            const uint32_t index = uint32_t(points.size() - 1);
            midpoint_of[{key.first, key.second}] = index;
            return index;
        };
        std::vector<Face> finer;
        for (const auto& f : faces) {
            const uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
            finer.push_back({f[0], ab, ca});
            finer.push_back({f[1], bc, ab});
            finer.push_back({f[2], ca, bc});
            finer.push_back({ab, bc, ca});
        }
        faces = std::move(finer);
    }
    TestMesh mesh;
    for (const auto& p : points) mesh.vertices.push_back(make_vertex(p[0], p[1], p[2], p[0], p[1], p[2]));
    for (const auto& f : faces) mesh.triangles.push_back({{f[0], f[1], f[2]}});
    return mesh;
}

TestMesh make_geodesic_sphere(int divisions) {
    const auto [corners, faces] = unit_icosahedron();
    const int n = std::max(divisions, 1);
    // A point of a face's triangular grid is named by the corners it mixes with their integer
    // weights (summing to n), sorted by corner: a point on an edge or corner gets the same name
    // from every face that holds it, so it is made once and shared, and made from its name alone.
    using Name = std::vector<std::pair<uint32_t, int>>;
    std::map<Name, uint32_t> index_of;
    TestMesh mesh;
    auto point = [&](const Face& face, int i, int j) {
        Name name;
        const int weights[3] = {n - i - j, i, j};
        for (int k = 0; k < 3; ++k)
            if (weights[k] > 0) name.push_back({face[size_t(k)], weights[k]});
        std::sort(name.begin(), name.end());
        auto [it, added] = index_of.emplace(name, uint32_t(mesh.vertices.size()));
        if (added) {
            Point p{0, 0, 0};
            for (const auto& [corner, weight] : name)
                for (int c = 0; c < 3; ++c) p[size_t(c)] += corners[corner][size_t(c)] * weight;
            p = on_sphere(p);
            mesh.vertices.push_back(make_vertex(p[0], p[1], p[2], p[0], p[1], p[2]));
        }
        return it->second;
    };
    for (const Face& face : faces)
        for (int i = 0; i < n; ++i)
            for (int j = 0; i + j < n; ++j) {
                // The grid's triangles wind as the face does: (i, j) -> (i + 1, j) -> (i, j + 1),
                // and the one pointing the other way beside it where there is room.
                mesh.triangles.push_back({{point(face, i, j), point(face, i + 1, j), point(face, i, j + 1)}});
                if (i + j + 1 < n)
                    mesh.triangles.push_back(
                        {{point(face, i + 1, j), point(face, i + 1, j + 1), point(face, i, j + 1)}});
            }
    return mesh;
}

TestMesh make_noisy_sphere(int divisions, const ScanNoise& noise) {
    TestMesh mesh = make_geodesic_sphere(divisions);
    for (emesh::Vertex& v : mesh.vertices) {
        const double x = v.position[0], y = v.position[1], z = v.position[2];
        const double radius = 1.0 + noise.amplitude * scan_noise(x, y, z, noise);
        // The normal stays radial: it is the unit position, and the OBJ leaves it out anyway.
        v = make_vertex(x * radius, y * radius, z * radius, x, y, z);
    }
    return mesh;
}

TestMesh make_scan_sphere(bool noisy) {
    ScanNoise noise;
    if (!noisy) noise.amplitude = 0;
    return make_noisy_sphere(kScanSphereDivisions, noise);
}

TestMesh make_cube() {
    TestMesh mesh;
    for (int i = 0; i < 8; ++i) {
        const double x = i & 1 ? 1 : -1, y = i & 2 ? 1 : -1, z = i & 4 ? 1 : -1;
        mesh.vertices.push_back(make_vertex(x, y, z, x, y, z));
    }
    // Each face as a quad, counter-clockwise seen from outside, split along its first diagonal.
    const uint32_t faces[6][4] = {
        {1, 3, 7, 5},  // +X
        {0, 4, 6, 2},  // -X
        {2, 6, 7, 3},  // +Y
        {0, 1, 5, 4},  // -Y
        {4, 5, 7, 6},  // +Z
        {0, 2, 3, 1},  // -Z
    };
    for (const auto& f : faces) {
        mesh.triangles.push_back({{f[0], f[1], f[2]}});
        mesh.triangles.push_back({{f[0], f[2], f[3]}});
    }
    return mesh;
}

TestMesh make_cube_hiding_a_cube() {
    TestMesh mesh = make_cube();
    const TestMesh small = make_cube();
    const uint32_t first = uint32_t(mesh.vertices.size());
    for (emesh::Vertex v : small.vertices) {
        for (float& c : v.position) c *= 0.5f;
        v.position[2] -= 3.0f;
        mesh.vertices.push_back(v);
    }
    for (emesh::Triangle t : small.triangles) {
        for (uint32_t& i : t.v) i += first;
        mesh.triangles.push_back(t);
    }
    return mesh;
}

TestMesh make_moebius_strip(int segments, int across, double half_width) {
    TestMesh mesh;
    auto point = [&](double u, double t) {
        const double r = 1.0 + t * std::cos(u / 2);
        return std::array<double, 3>{r * std::cos(u), t * std::sin(u / 2), r * std::sin(u)};
    };
    for (int i = 0; i < segments; ++i) {
        const double u = 2.0 * kPi * i / segments;
        for (int j = 0; j <= across; ++j) {
            const double t = -half_width + 2.0 * half_width * j / across;
            const auto p = point(u, t);
            // The strip's normal, d/du x d/dt, from central differences: one of its two sides,
            // which comes back reversed after one turn.
            const double h = 1e-5;
            const auto pu0 = point(u - h, t), pu1 = point(u + h, t), pt0 = point(u, t - h), pt1 = point(u, t + h);
            const double du[3] = {pu1[0] - pu0[0], pu1[1] - pu0[1], pu1[2] - pu0[2]};
            const double dt[3] = {pt1[0] - pt0[0], pt1[1] - pt0[1], pt1[2] - pt0[2]};
            mesh.vertices.push_back(make_vertex(p[0], p[1], p[2], du[1] * dt[2] - du[2] * dt[1],
                                                du[2] * dt[0] - du[0] * dt[2], du[0] * dt[1] - du[1] * dt[0]));
        }
    }
    auto vertex = [&](int i, int j) { return uint32_t(i * (across + 1) + j); };
    for (int i = 0; i < segments; ++i) {
        for (int j = 0; j < across; ++j) {
            // After the last segment the strip meets its start upside down: t becomes -t.
            const bool seam = i + 1 == segments;
            const uint32_t a = vertex(i, j), d = vertex(i, j + 1);
            const uint32_t b = seam ? vertex(0, across - j) : vertex(i + 1, j);
            const uint32_t c = seam ? vertex(0, across - j - 1) : vertex(i + 1, j + 1);
            mesh.triangles.push_back({{a, b, c}});
            mesh.triangles.push_back({{a, c, d}});
        }
    }
    return mesh;
}

TestMesh make_tilted_tube(int segments, int rings, double half_length, double tilt_deg) {
    TestMesh mesh;
    const double tilt = tilt_deg * kPi / 180, c = std::cos(tilt), s = std::sin(tilt);
    // The tube about +Y, then turned about +Z: (x, y) -> (c x - s y, s x + c y).
    auto turned = [&](double x, double y, double z) { return std::array<double, 3>{c * x - s * y, s * x + c * y, z}; };
    for (int ring = 0; ring <= rings; ++ring) {
        const double y = -half_length + 2.0 * half_length * ring / rings;
        for (int k = 0; k < segments; ++k) {
            const double azimuth = 2.0 * kPi * k / segments;
            const auto p = turned(std::sin(azimuth), y, std::cos(azimuth));
            const auto n = turned(std::sin(azimuth), 0, std::cos(azimuth));
            mesh.vertices.push_back(make_vertex(p[0], p[1], p[2], n[0], n[1], n[2]));
        }
    }
    for (int ring = 0; ring < rings; ++ring)
        for (int k = 0; k < segments; ++k) {
            const uint32_t a = uint32_t(ring * segments + k), b = uint32_t(ring * segments + (k + 1) % segments);
            const uint32_t d = a + uint32_t(segments), e = b + uint32_t(segments);
            // Counter-clockwise seen from outside: the azimuth grows from +Z toward +X.
            mesh.triangles.push_back({{a, b, e}});
            mesh.triangles.push_back({{a, e, d}});
        }
    return mesh;
}

TestMesh make_torus(int around, int across, double major, double minor) {
    TestMesh mesh;
    for (int i = 0; i < around; ++i) {
        const double phi = 2.0 * kPi * i / around;
        for (int j = 0; j < across; ++j) {
            const double theta = 2.0 * kPi * j / across;
            // The tube's normal: outward from the centre circle, tilted by theta toward +Y.
            const double nx = std::cos(theta) * std::cos(phi), ny = std::sin(theta), nz = std::cos(theta) * std::sin(phi);
            mesh.vertices.push_back(make_vertex(major * std::cos(phi) + minor * nx, minor * ny,
                                                major * std::sin(phi) + minor * nz, nx, ny, nz));
        }
    }
    auto index = [&](int i, int j) { return uint32_t((i % around) * across + (j % across)); };
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < across; ++j) {
            // Counter-clockwise seen from outside.
            const uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
            mesh.triangles.push_back({{a, d, c}});
            mesh.triangles.push_back({{a, c, b}});
        }
    return mesh;
}

TestMesh make_flat_cube() {
    TestMesh cube = make_cube();
    for (const emesh::Triangle& t : cube.triangles) {
        const float* a = cube.vertices[t.v[0]].position;
        const float* b = cube.vertices[t.v[1]].position;
        const float* c = cube.vertices[t.v[2]].position;
        const float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        std::array<float, 3> n = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                  e1[0] * e2[1] - e1[1] * e2[0]};
        const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (float& x : n) x /= length;  // an axis: exactly unit
        cube.corner_normals.push_back({n, n, n});
    }
    return cube;
}

namespace {

// The render vertices of `mesh` (SPEC.md, format 1.2): per welded vertex in order, one per
// distinct corner normal (bit for bit), first seen first. False when no vertex has two.
bool render_vertices_of(const TestMesh& mesh, std::vector<emesh::Vertex>& vertices, std::vector<uint32_t>& map,
                        std::vector<emesh::Triangle>& triangles) {
    if (mesh.corner_normals.empty()) return false;
    std::vector<std::vector<std::pair<std::array<float, 3>, uint32_t>>> normals_of(mesh.vertices.size());
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            auto& seen = normals_of[mesh.triangles[t].v[k]];
            const std::array<float, 3>& n = mesh.corner_normals[t][k];
            bool known = false;
            for (const auto& s : seen) known = known || std::memcmp(s.first.data(), n.data(), sizeof n) == 0;
            if (!known) seen.push_back({n, 0});
        }
    bool split = false;
    for (uint32_t v = 0; v < normals_of.size(); ++v) {
        split = split || normals_of[v].size() > 1;
        for (auto& [normal, id] : normals_of[v]) {
            id = uint32_t(vertices.size());
            emesh::Vertex rv = mesh.vertices[v];
            std::copy(normal.begin(), normal.end(), rv.normal);
            vertices.push_back(rv);
            map.push_back(v);
        }
    }
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        emesh::Triangle rt{};
        for (int k = 0; k < 3; ++k)
            for (const auto& [normal, id] : normals_of[mesh.triangles[t].v[k]])
                if (std::memcmp(normal.data(), mesh.corner_normals[t][k].data(), sizeof normal) == 0) rt.v[k] = id;
        triangles.push_back(rt);
    }
    return split;
}

}  // namespace

std::vector<uint8_t> to_emesh_bytes(const TestMesh& input_mesh, float crease_angle_deg) {
    // Only the vertices some triangle uses, in their order (SPEC.md: one per position used).
    TestMesh mesh;
    {
        std::vector<uint32_t> renumbered(input_mesh.vertices.size(), emesh::kNoIndex);
        for (const emesh::Triangle& t : input_mesh.triangles)
            for (uint32_t v : t.v) renumbered.at(v) = 0;
        for (size_t v = 0; v < renumbered.size(); ++v) {
            if (renumbered[v] == emesh::kNoIndex) continue;
            renumbered[v] = uint32_t(mesh.vertices.size());
            mesh.vertices.push_back(input_mesh.vertices[v]);
        }
        for (emesh::Triangle t : input_mesh.triangles) {
            for (uint32_t& v : t.v) v = renumbered[v];
            mesh.triangles.push_back(t);
        }
        mesh.corner_normals = input_mesh.corner_normals;
    }
    // Every triangle side by its unordered pair of vertices: the map keeps the pairs sorted by
    // (smaller, larger), the order SPEC.md asks of EDGE, and each pair's sides in triangle order,
    // so the first two are f0 and f1.
    struct Side {
        uint32_t from, to, third, face;
    };
    std::map<std::pair<uint32_t, uint32_t>, std::vector<Side>> sides_of;
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const uint32_t* v = mesh.triangles[t].v;
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
            sides_of[std::minmax(a, b)].push_back({a, b, c, t});
        }
    }
    auto face_normal = [&](uint32_t t) {
        const float* p[3];
        for (int k = 0; k < 3; ++k) p[k] = mesh.vertices[mesh.triangles[t].v[k]].position;
        const double e1[3] = {double(p[1][0]) - p[0][0], double(p[1][1]) - p[0][1], double(p[1][2]) - p[0][2]};
        const double e2[3] = {double(p[2][0]) - p[0][0], double(p[2][1]) - p[0][1], double(p[2][2]) - p[0][2]};
        return std::array<double, 3>{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                     e1[0] * e2[1] - e1[1] * e2[0]};
    };
    const double cos_crease = std::cos(double(crease_angle_deg) * kPi / 180.0);
    std::vector<emesh::Edge> edges;
    std::vector<emesh::Evo> evos;
    for (const auto& [pair, list] : sides_of) {
        const Side& first = list[0];
        emesh::Edge edge{};
        edge.v0 = first.from;
        edge.v1 = first.to;
        edge.v2 = first.third;
        edge.f0 = first.face;
        edge.face_count = uint32_t(list.size());
        edge.v3 = emesh::kNoIndex;
        edge.f1 = emesh::kNoIndex;
        if (list.size() == 1) {
            edge.flags = emesh::kEdgeBoundary | emesh::kEdgeAlwaysDraw;
        } else {
            const Side& second = list[1];
            edge.v3 = second.third;
            edge.f1 = second.face;
            if (second.from == first.from) edge.flags |= emesh::kEdgeInconsistent;
            if (list.size() > 2) {
                edge.flags |= emesh::kEdgeNonManifold | emesh::kEdgeAlwaysDraw;
            } else {
                // The dihedral angle of the two faces oriented alike across the edge.
                const auto a = face_normal(first.face), b = face_normal(second.face);
                const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
                const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
                double c = la > 0 && lb > 0 ? (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb) : 1.0;
                if (edge.flags & emesh::kEdgeInconsistent) c = -c;
                if (c < cos_crease) edge.flags |= emesh::kEdgeCrease;
            }
        }
        emesh::Evo evo{};
        copy3(evo.v0, mesh.vertices[edge.v0].position);
        copy3(evo.v1, mesh.vertices[edge.v1].position);
        copy3(evo.v2, mesh.vertices[edge.v2].position);
        const bool always = edge.flags & emesh::kEdgeAlwaysDraw;
        copy3(evo.v3, mesh.vertices[always ? edge.v2 : edge.v3].position);
        copy3(evo.n0, mesh.vertices[edge.v0].normal);
        copy3(evo.n1, mesh.vertices[edge.v1].normal);
        edges.push_back(edge);
        evos.push_back(evo);
    }
    char metadata[160];
    std::snprintf(metadata, sizeof metadata,
                  "{\"generator\":\"inkfin render tests\",\"source\":\"test_meshes.cpp\",\"options\":{\"crease_angle\":%.9g}}",
                  double(crease_angle_deg));
    const std::string meta = metadata;

    emesh::WriteInput input{};
    input.sections = {
        {emesh::kTagVertices, sizeof(emesh::Vertex), mesh.vertices.size(), mesh.vertices.data()},
        {emesh::kTagTriangles, sizeof(emesh::Triangle), mesh.triangles.size(), mesh.triangles.data()},
        {emesh::kTagEdges, sizeof(emesh::Edge), edges.size(), edges.data()},
        {emesh::kTagEvos, sizeof(emesh::Evo), evos.size(), evos.data()},
        {emesh::kTagMetadata, 1, meta.size(), meta.data()},
    };
    emesh::compute_bounds({mesh.vertices.data(), mesh.vertices.size()}, input.bbox_min, input.bbox_max,
                          input.radius);
    std::vector<emesh::Vertex> render_vertices;
    std::vector<uint32_t> render_map;
    std::vector<emesh::Triangle> render_triangles;
    if (render_vertices_of(mesh, render_vertices, render_map, render_triangles)) {
        input.render_vertices = {render_vertices.data(), render_vertices.size()};
        input.render_map = {render_map.data(), render_map.size()};
        input.render_triangles = {render_triangles.data(), render_triangles.size()};
    }
    std::vector<uint8_t> bytes = emesh::serialize(input);
    // A test file is a valid file: anything the validator finds is a mistake here.
    const std::vector<emesh::Error> problems = emesh::validate(bytes.data(), bytes.size());
    if (!problems.empty()) throw std::runtime_error("test mesh fails validation: " + problems.front().message);
    return bytes;
}

void write_emesh(const std::string& path, const TestMesh& mesh) {
    const std::vector<uint8_t> bytes = to_emesh_bytes(mesh);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path);
}

void write_obj(const std::string& path, const std::vector<TestMesh>& parts) {
    std::ofstream out(path);
    size_t base = 1;  // OBJ counts vertices from 1, across the whole file
    for (const TestMesh& mesh : parts) {
        for (const emesh::Vertex& v : mesh.vertices)
            out << "v " << v.position[0] << ' ' << v.position[1] << ' ' << v.position[2] << '\n';
        for (const emesh::Triangle& t : mesh.triangles)
            out << "f " << base + t.v[0] << ' ' << base + t.v[1] << ' ' << base + t.v[2] << '\n';
        base += mesh.vertices.size();
    }
    if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace inkfin_test
