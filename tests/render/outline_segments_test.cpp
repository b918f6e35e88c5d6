// The outline's segments and links on the GPU (runtime/outline_segments.h) against answers worked
// out here on the CPU from the file's EDGE section and the camera: which edges the outline draws
// (README's rule written out again: silhouettes, boundaries, baked creases where lit, the crease
// angle, creases off, the simplification's drop), and how their ends link (two ends at a vertex
// always; at a junction the straightest pairs first, under a turn of 120 degrees, ties to the far
// vertices' key). Like the fins, the extraction keeps the edges the surface hides (the depth test
// hides their ink); on the convex shapes here the rule leaves none of those.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <epoxy/gl.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>

#include "anim/pose.h"
#include "baked_meshes.h"
#include "camera.h"
#include "coverage_mask.h"
#include "emesh.h"
#include "framebuffer.h"
#include "gpu_mesh.h"
#include "in_process.h"
#include "inkfin/render.h"
#include "loaded_mesh.h"
#include "outline_segments.h"
#include "render_harness.h"
#include "render_internals.h"
#include "test_meshes.h"
#include "uniform_blocks.h"
#include "uniform_buffer.h"

namespace inkfin_test {
namespace {

using inkfin::CreaseRule;
using inkfin::OutlineSegments;
constexpr uint32_t kNone = OutlineSegments::kNoLink;
constexpr uint32_t kVertexEndKey = 0xfffffffeu;
constexpr int kSize = 256;

using Vec = std::array<double, 3>;
using EdgeKey = std::pair<uint32_t, uint32_t>;  // EDGE's (v0, v1)
// A segment end named by what it is, not by the slot the GPU gave it: its edge and its vertex.
struct End {
    EdgeKey edge;
    uint32_t vertex;
    bool operator<(const End& o) const { return std::tie(edge, vertex) < std::tie(o.edge, o.vertex); }
    bool operator==(const End& o) const { return edge == o.edge && vertex == o.vertex; }
};
constexpr End kNoEnd{{kNone, kNone}, kNone};

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }
Vec to_vec(const float p[3]) { return {p[0], p[1], p[2]}; }
Vec to_vec(glm::vec3 p) { return {p.x, p.y, p.z}; }

// A file mapped for the CPU's answers and uploaded for the GPU's.
struct MeshFile {
    inkfin::LoadedMesh loaded;
    inkfin::GpuMesh gpu;
    const emesh::View& view() const { return loaded.view; }
    std::vector<Vec> positions() const {  // the welded vertices EDGE indexes
        std::vector<Vec> out;
        for (size_t v = 0; v < view().vertices.size; ++v) out.push_back(to_vec(view().vertices[v].position));
        return out;
    }
};

std::unique_ptr<MeshFile> open_mesh(const std::string& path) {
    make_test_context_current();
    auto mesh = std::make_unique<MeshFile>();
    mesh->loaded = inkfin::load_mesh(path);
    mesh->gpu = inkfin::upload_mesh(mesh->loaded);
    return mesh;
}

const std::string& test_file(const std::string& name, const TestMesh& mesh) {
    static std::map<std::string, std::string> files;
    auto found = files.find(name);
    if (found == files.end()) {
        const std::string path = scratch_dir() + name;
        write_emesh(path, mesh);
        found = files.emplace(name, path).first;
    }
    return found->second;
}

// The camera of docs/conventions.md about the model, perspective, kSize square; the light toward
// `light` in world space. Uploaded where the passes read it (binding INKFIN_FRAME_BLOCK).
inkfin::FrameBlock frame_for(glm::vec3 center, float radius, float azimuth, float elevation, glm::vec3 light,
                             float alpha) {
    inkfin::CameraInput input;
    input.target = center;
    input.radius = radius;
    input.azimuth_deg = azimuth;
    input.elevation_deg = elevation;
    input.width = kSize;
    input.height = kSize;
    const inkfin::Camera camera = inkfin::make_camera(input);
    inkfin::FrameBlock frame;
    frame.view_projection = camera.view_projection;
    frame.eye = camera.eye;
    frame.ortho = 0;
    frame.toward_viewer = camera.toward_viewer;
    frame.alpha = alpha;
    frame.light_world = glm::normalize(light);
    frame.viewport = glm::vec2(float(kSize));
    static inkfin::UniformBuffer<inkfin::FrameBlock> buffer;
    buffer.upload(frame);
    return frame;
}

inkfin::FrameBlock frame_for(const MeshFile& mesh, float azimuth, float elevation, glm::vec3 light, float alpha = 0.0f) {
    return frame_for(mesh.loaded.bbox_center, mesh.loaded.radius, azimuth, elevation, light, alpha);
}

inkfin::OutlineSettings settings_for(CreaseRule creases, float crease_angle = 0.0f) {
    inkfin::OutlineSettings settings;
    settings.line_width_px = 3.0f;
    settings.creases = creases;
    settings.crease_angle_deg = crease_angle;
    return settings;
}

// The corner-on view of the cube [-1, 1]^3: the eye on the diagonal through (1, 1, 1).
const float kCornerOnElevation = float(std::atan(1.0 / std::sqrt(2.0)) * 180.0 / 3.14159265358979323846);

// ---- The rule, written out again (README "The outline") ----

struct Expected {
    std::set<EdgeKey> drawn;
    std::set<EdgeKey> uncertain;  // within rounding of a decision: either answer is right
};

Expected classify(const emesh::View& view, const std::vector<Vec>& p, const inkfin::FrameBlock& frame,
                  CreaseRule creases, float crease_angle_deg) {
    const double eps = 1e-5;
    bool two_sided = false;
    for (size_t e = 0; e < view.edges.size; ++e)
        two_sided = two_sided || (view.edges[e].flags & (emesh::kEdgeBoundary | emesh::kEdgeInconsistent));
    // CREASE is the bake's decision of what to draw from format 1.2 on; older files draw none.
    const bool baked_valid = view.header->minor >= 2;
    const Vec light = to_vec(frame.light_world), eye = to_vec(frame.eye);
    const double crease_cos = std::cos(double(crease_angle_deg) * 3.14159265358979323846 / 180.0);
    Expected out;
    for (size_t e = 0; e < view.edges.size; ++e) {
        const emesh::Edge& edge = view.edges[e];
        const EdgeKey key{edge.v0, edge.v1};
        const uint32_t v3 = (edge.flags & emesh::kEdgeAlwaysDraw) ? edge.v2 : edge.v3;
        const Vec& p0 = p[edge.v0];
        const Vec face0 = cross(sub(p[edge.v1], p0), sub(p[edge.v2], p0));
        const Vec face1 = cross(sub(p[v3], p0), sub(p[edge.v1], p0));
        const Vec to_viewer = sub(eye, p0);
        const double l0 = norm(face0), l1 = norm(face1), lv = norm(to_viewer);
        const double c0 = l0 > 0 ? dot(face0, to_viewer) / (l0 * lv) : 0.0;
        const double c1 = l1 > 0 ? dot(face1, to_viewer) / (l1 * lv) : 0.0;
        bool uncertain = (l0 > 0 && std::abs(c0) < eps) || (l1 > 0 && std::abs(c1) < eps);
        const bool front0 = c0 > 0, front1 = c1 > 0;
        bool drawn = false;
        if (front0 != front1) {
            drawn = true;
        } else if (l0 > 0 && l1 > 0) {
            bool crease = false;
            if (creases == CreaseRule::baked) {
                crease = baked_valid && (edge.flags & emesh::kEdgeCrease);
                Vec n0 = {face0[0] / l0, face0[1] / l0, face0[2] / l0}, n1 = {face1[0] / l1, face1[1] / l1, face1[2] / l1};
                if (two_sided && dot(n0, to_viewer) < 0) n0 = {-n0[0], -n0[1], -n0[2]};
                if (two_sided && dot(n1, to_viewer) < 0) n1 = {-n1[0], -n1[1], -n1[2]};
                const double lit0 = dot(n0, light) - frame.alpha, lit1 = dot(n1, light) - frame.alpha;
                if (crease && std::max(lit0, lit1) > -eps && std::max(lit0, lit1) < eps) uncertain = true;
                crease = crease && (lit0 >= 0 || lit1 >= 0);
            } else if (creases == CreaseRule::angle) {
                const double c = dot(face0, face1) / (l0 * l1);
                if (std::abs(c - crease_cos) < eps) uncertain = true;
                crease = c < crease_cos;
            }
            drawn = crease && (front0 || two_sided);
        }
        if (drawn) out.drawn.insert(key);
        if (uncertain) out.uncertain.insert(key);
    }
    return out;
}

// ---- What the GPU gave ----

EdgeKey edge_of(const inkfin::ContourSegment& s) { return {s.edges.x, s.edges.z}; }
uint32_t vertex_of(const inkfin::ContourSegment& s, uint32_t end) { return end == 0 ? s.edges.x : s.edges.z; }
uint32_t link_of(const OutlineSegments::ReadBack& r, uint32_t segment, uint32_t end) {
    return end == 0 ? r.links[segment].a : r.links[segment].b;
}

std::set<EdgeKey> extracted_edges(const OutlineSegments::ReadBack& r) {
    std::set<EdgeKey> out;
    for (const auto& s : r.segments) EXPECT_TRUE(out.insert(edge_of(s)).second) << "an edge twice";
    return out;
}

// The extraction against the CPU's answer, but for the edges within rounding of a decision.
void expect_same_edges(const std::set<EdgeKey>& gpu, const Expected& cpu) {
    auto certain = [&](const std::set<EdgeKey>& edges) {
        std::set<EdgeKey> out;
        for (const EdgeKey& e : edges)
            if (!cpu.uncertain.count(e)) out.insert(e);
        return out;
    };
    EXPECT_EQ(certain(gpu), certain(cpu.drawn));
}

// Every stored segment as the chain stage reads it: its ends where its EDGE vertices are, keyed
// by them; its links symmetric, between ends at one vertex; an end free exactly where unlinked.
void expect_well_formed(const OutlineSegments::ReadBack& r, const std::vector<Vec>& positions) {
    ASSERT_EQ(r.links.size(), r.segments.size());
    for (uint32_t s = 0; s < r.segments.size(); ++s) {
        const inkfin::ContourSegment& seg = r.segments[s];
        SCOPED_TRACE("segment " + std::to_string(s));
        EXPECT_EQ(seg.edges.y, kVertexEndKey);
        EXPECT_EQ(seg.edges.w, kVertexEndKey);
        EXPECT_EQ(seg.a.w, 0.0f);
        EXPECT_EQ(seg.b.w, 0.0f);
        EXPECT_EQ(seg.info.y, 0u);
        EXPECT_EQ(seg.info.z, 0u);
        EXPECT_EQ(seg.info.w, 0u);
        EXPECT_EQ(seg.info.x & ~3u, 0u);
        ASSERT_LT(seg.edges.x, positions.size());
        ASSERT_LT(seg.edges.z, positions.size());
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(double((&seg.a.x)[k]), positions[seg.edges.x][k], 1e-6);
            EXPECT_NEAR(double((&seg.b.x)[k]), positions[seg.edges.z][k], 1e-6);
        }
        for (uint32_t end = 0; end < 2; ++end) {
            const uint32_t l = link_of(r, s, end);
            const bool free_end = (seg.info.x >> end) & 1u;
            EXPECT_EQ(free_end, l == kNone) << "end " << end;
            if (l == kNone) continue;
            ASSERT_LT(l / 2, r.segments.size());
            EXPECT_NE(l / 2, s) << "a segment linked to itself";
            EXPECT_EQ(link_of(r, l / 2, l % 2), s * 2 + end) << "links are symmetric";
            EXPECT_EQ(vertex_of(r.segments[l / 2], l % 2), vertex_of(seg, end)) << "linked ends share a vertex";
        }
    }
}

// The links by what the ends are: the same frame must give the same map whatever the slots.
std::map<End, End> links_by_end(const OutlineSegments::ReadBack& r) {
    std::map<End, End> out;
    for (uint32_t s = 0; s < r.segments.size(); ++s)
        for (uint32_t end = 0; end < 2; ++end) {
            const uint32_t l = link_of(r, s, end);
            const End from{edge_of(r.segments[s]), vertex_of(r.segments[s], end)};
            out[from] = l == kNone ? kNoEnd : End{edge_of(r.segments[l / 2]), vertex_of(r.segments[l / 2], l % 2)};
        }
    return out;
}

// ---- The linking rule, written out again ----

std::array<double, 2> pixel(const inkfin::FrameBlock& frame, const Vec& p) {
    const glm::dvec4 c = glm::dmat4(frame.view_projection) * glm::dvec4(p[0], p[1], p[2], 1.0);
    return {(c.x / c.w * 0.5 + 0.5) * frame.viewport.x, (c.y / c.w * 0.5 + 0.5) * frame.viewport.y};
}

// Per end of the drawn edges, the end it continues into (kNoEnd: none): at a vertex two ends
// link; three to eight pair greedily by the cosine of their outward screen directions (in steps
// of 1/4096, lowest first; equal steps go to the smaller pair of far vertices) while the turn
// is under 120 degrees (cosine below 0.5); more than eight link nowhere.
std::map<End, End> expected_links(const std::set<EdgeKey>& drawn, const std::vector<Vec>& p,
                                  const inkfin::FrameBlock& frame) {
    std::map<uint32_t, std::vector<std::pair<End, uint32_t>>> at;  // vertex: (end, far vertex)
    for (const EdgeKey& e : drawn) {
        at[e.first].push_back({End{e, e.first}, e.second});
        at[e.second].push_back({End{e, e.second}, e.first});
    }
    std::map<End, End> out;
    for (const auto& [vertex, ends] : at) {
        for (const auto& end : ends) out[end.first] = kNoEnd;
        if (ends.size() == 2) {
            out[ends[0].first] = ends[1].first;
            out[ends[1].first] = ends[0].first;
        }
        if (ends.size() < 3 || ends.size() > 8) continue;
        const auto here = pixel(frame, p[vertex]);
        std::vector<std::array<double, 2>> dir;
        for (const auto& end : ends) {
            const auto there = pixel(frame, p[end.second]);
            const double dx = there[0] - here[0], dy = there[1] - here[1], len = std::hypot(dx, dy);
            dir.push_back(len > 1e-6 ? std::array<double, 2>{dx / len, dy / len} : std::array<double, 2>{0, 0});
        }
        std::vector<bool> paired(ends.size(), false);
        for (;;) {
            long best_step = 0;
            std::pair<uint32_t, uint32_t> best_key{};
            int bi = -1, bj = -1;
            for (size_t i = 0; i < ends.size(); ++i)
                for (size_t j = i + 1; j < ends.size(); ++j) {
                    if (paired[i] || paired[j]) continue;
                    const long step = std::lround(std::nearbyint((dir[i][0] * dir[j][0] + dir[i][1] * dir[j][1]) * 4096.0));
                    const std::pair<uint32_t, uint32_t> key{std::min(ends[i].second, ends[j].second),
                                                            std::max(ends[i].second, ends[j].second)};
                    if (bi < 0 || step < best_step || (step == best_step && key < best_key)) {
                        bi = int(i), bj = int(j), best_step = step, best_key = key;
                    }
                }
            if (bi < 0 || best_step >= 2048) break;
            out[ends[bi].first] = ends[bj].first;
            out[ends[bj].first] = ends[bi].first;
            paired[bi] = paired[bj] = true;
        }
    }
    return out;
}

OutlineSegments::ReadBack extract(OutlineSegments& segments, const MeshFile& mesh, const inkfin::FrameBlock& frame,
                                  const inkfin::OutlineSettings& settings) {
    segments.extract(mesh.gpu, frame, settings);
    return segments.read_back();
}

// ---- Tests ----

TEST(OutlineSegments, ASpheresSilhouetteIsOneClosedLoop) {
    const auto mesh = open_mesh(test_file("outline_icosphere.emesh", make_icosphere(3)));
    OutlineSegments segments;
    segments.attach(mesh->gpu);
    const auto frame = frame_for(*mesh, 30.0f, 20.0f, {-1.0f, 1.0f, 1.0f});
    const auto positions = mesh->positions();
    const Expected cpu = classify(mesh->view(), positions, frame, CreaseRule::baked, 0.0f);
    ASSERT_TRUE(cpu.uncertain.empty()) << "a view with no face edge-on, so the loop is known";
    const auto r = extract(segments, *mesh, frame, settings_for(CreaseRule::baked));
    EXPECT_EQ(r.found, r.segments.size());
    expect_same_edges(extracted_edges(r), cpu);
    expect_well_formed(r, positions);
    ASSERT_GT(r.segments.size(), 20u);
    // Every end linked, and following the links from one segment visits all and comes back.
    for (uint32_t s = 0; s < r.segments.size(); ++s) {
        EXPECT_NE(r.links[s].a, kNone) << s;
        EXPECT_NE(r.links[s].b, kNone) << s;
    }
    uint32_t segment = 0, end = 1, visited = 0;  // leave segment 0 by its b
    do {
        const uint32_t l = link_of(r, segment, end);
        ASSERT_NE(l, kNone);
        segment = l / 2;
        end = 1 - l % 2;  // in at one end, out at the other
        ++visited;
    } while (segment != 0 && visited <= r.segments.size());
    EXPECT_EQ(segment, 0u);
    EXPECT_EQ(visited, r.segments.size()) << "one loop through every segment";
}

// The cube seen corner-on: a hexagon of silhouette edges around the Y of the three creases that
// meet at the front corner (1, 1, 1) (welded vertex 7), 9 edges; the three creases at the back
// corner face away and are left out (a closed mesh), the faces' diagonals are no creases.
TEST(OutlineSegments, ACubeCornerOnGivesTheHexagonAndTheY) {
    const auto mesh = open_mesh(flat_cube_file());  // format 1.2: the bake's CREASE bits count
    OutlineSegments segments;
    segments.attach(mesh->gpu);
    const auto frame = frame_for(*mesh, 45.0f, kCornerOnElevation, {1.0f, 1.0f, 1.0f});
    const auto positions = mesh->positions();
    ASSERT_EQ(positions.size(), 8u);
    ASSERT_EQ(positions[7], (Vec{1, 1, 1}));
    const Expected cpu = classify(mesh->view(), positions, frame, CreaseRule::baked, 0.0f);
    EXPECT_TRUE(cpu.uncertain.empty());
    EXPECT_EQ(cpu.drawn.size(), 9u);
    const auto r = extract(segments, *mesh, frame, settings_for(CreaseRule::baked));
    const std::set<EdgeKey> drawn = extracted_edges(r);
    expect_same_edges(drawn, cpu);
    EXPECT_EQ(drawn.size(), 9u);
    expect_well_formed(r, positions);
    EXPECT_EQ(links_by_end(r), expected_links(drawn, positions, frame));

    // The same, said without the rule's arithmetic. At each hexagon corner its two silhouette
    // edges continue each other: at the three corners next to vertex 7 (3, 5, 6) an arm of the Y
    // meets them too and ends there (the sides turn by 60 degrees, an arm and a side by 120); at
    // the other three (1, 2, 4, next to the hidden back corner 0) they are the only ends. At the
    // middle the three arms are 120 degrees apart on the screen, a three-way tie that goes to the
    // pair whose far ends are the two lowest vertices, and the third arm ends there.
    const std::map<End, End> links = links_by_end(r);
    auto is_arm = [](const EdgeKey& e) { return e.first == 7 || e.second == 7; };
    for (uint32_t v = 1; v <= 6; ++v) {
        std::vector<End> silhouette, arms;
        for (const EdgeKey& e : drawn)
            if (e.first == v || e.second == v) (is_arm(e) ? arms : silhouette).push_back(End{e, v});
        const bool next_to_7 = v == 3 || v == 5 || v == 6;
        ASSERT_EQ(silhouette.size(), 2u) << v;
        ASSERT_EQ(arms.size(), next_to_7 ? 1u : 0u) << v;
        EXPECT_EQ(links.at(silhouette[0]), silhouette[1]) << v;
        EXPECT_EQ(links.at(silhouette[1]), silhouette[0]) << v;
        if (next_to_7) {
            EXPECT_EQ(links.at(arms[0]), kNoEnd) << v;
        }
    }
    std::vector<End> middle;
    for (const EdgeKey& e : drawn)
        if (is_arm(e)) middle.push_back(End{e, 7});
    ASSERT_EQ(middle.size(), 3u);
    auto far = [](const End& end) { return end.edge.first == 7 ? end.edge.second : end.edge.first; };
    std::sort(middle.begin(), middle.end(), [&](const End& x, const End& y) { return far(x) < far(y); });
    EXPECT_EQ(links.at(middle[0]), middle[1]);
    EXPECT_EQ(links.at(middle[1]), middle[0]);
    EXPECT_EQ(links.at(middle[2]), kNoEnd);
}

// Off the diagonal the Y is no longer symmetric: the straightest pair of arms continues.
TEST(OutlineSegments, AJunctionPairsItsStraightestEnds) {
    const auto mesh = open_mesh(flat_cube_file());
    OutlineSegments segments;
    segments.attach(mesh->gpu);
    const auto positions = mesh->positions();
    for (const auto& [azimuth, elevation] : std::vector<std::pair<float, float>>{{30, 25}, {60, 40}, {45, 10}, {20, 50}}) {
        SCOPED_TRACE("view " + std::to_string(azimuth) + "," + std::to_string(elevation));
        const auto frame = frame_for(*mesh, azimuth, elevation, {1.0f, 1.0f, 1.0f});
        const Expected cpu = classify(mesh->view(), positions, frame, CreaseRule::baked, 0.0f);
        EXPECT_TRUE(cpu.uncertain.empty());
        const auto r = extract(segments, *mesh, frame, settings_for(CreaseRule::baked));
        const std::set<EdgeKey> drawn = extracted_edges(r);
        expect_same_edges(drawn, cpu);
        expect_well_formed(r, positions);
        EXPECT_EQ(links_by_end(r), expected_links(drawn, positions, frame));
    }
}

TEST(OutlineSegments, CreasesOffGiveOnlyTheSilhouette) {
    const auto mesh = open_mesh(flat_cube_file());
    OutlineSegments segments;
    segments.attach(mesh->gpu);
    const auto frame = frame_for(*mesh, 45.0f, kCornerOnElevation, {1.0f, 1.0f, 1.0f});
    const auto positions = mesh->positions();
    const auto r = extract(segments, *mesh, frame, settings_for(CreaseRule::none));
    const std::set<EdgeKey> drawn = extracted_edges(r);
    EXPECT_EQ(drawn.size(), 6u);
    for (const EdgeKey& e : drawn) EXPECT_TRUE(e.first != 7 && e.second != 7) << "no arm of the Y";
    expect_same_edges(drawn, classify(mesh->view(), positions, frame, CreaseRule::none, 0.0f));
    expect_well_formed(r, positions);
    // The hexagon alone: a closed loop, every end linked to the next side.
    for (const auto& links : r.links) {
        EXPECT_NE(links.a, kNone);
        EXPECT_NE(links.b, kNone);
    }
}

// A baked crease between two faces in the black is left out; with --crease-angle every edge
// sharper than the angle is drawn, lit or not, and a file older than 1.2 draws no baked crease.
TEST(OutlineSegments, TheLitRuleAndTheCreaseAngle) {
    {
        const auto mesh = open_mesh(flat_cube_file());
        OutlineSegments segments;
        segments.attach(mesh->gpu);
        const auto positions = mesh->positions();
        // Lit from +X: the +Y and +Z faces are in the black, so the arm between them goes.
        const auto frame = frame_for(*mesh, 45.0f, kCornerOnElevation, {1.0f, -0.2f, -0.2f});
        const Expected cpu = classify(mesh->view(), positions, frame, CreaseRule::baked, 0.0f);
        EXPECT_TRUE(cpu.uncertain.empty());
        const auto r = extract(segments, *mesh, frame, settings_for(CreaseRule::baked));
        const std::set<EdgeKey> drawn = extracted_edges(r);
        expect_same_edges(drawn, cpu);
        EXPECT_EQ(drawn.size(), 8u);
        const uint32_t plus_y_plus_z_corner = 6;  // (-1, 1, 1): the arm from 7 to it lies between +Y and +Z
        EXPECT_FALSE(drawn.count(EdgeKey{plus_y_plus_z_corner, 7u}) || drawn.count(EdgeKey{7u, plus_y_plus_z_corner}));
        expect_well_formed(r, positions);
        EXPECT_EQ(links_by_end(r), expected_links(drawn, positions, frame));  // the two arms left meet
    }
    const auto mesh = open_mesh(cube_file());  // format 1.0: its CREASE flags draw nothing
    OutlineSegments segments;
    segments.attach(mesh->gpu);
    const auto positions = mesh->positions();
    const auto frame = frame_for(*mesh, 45.0f, kCornerOnElevation, {1.0f, -0.2f, -0.2f});
    EXPECT_EQ(extracted_edges(extract(segments, *mesh, frame, settings_for(CreaseRule::baked))).size(), 6u);
    for (float angle : {50.0f, 100.0f}) {
        SCOPED_TRACE("crease angle " + std::to_string(angle));
        const Expected cpu = classify(mesh->view(), positions, frame, CreaseRule::angle, angle);
        const auto r = extract(segments, *mesh, frame, settings_for(CreaseRule::angle, angle));
        const std::set<EdgeKey> drawn = extracted_edges(r);
        expect_same_edges(drawn, cpu);
        EXPECT_EQ(drawn.size(), angle < 90.0f ? 9u : 6u);
        expect_well_formed(r, positions);
    }
}

// The same frame twice gives the same links for the same segments, however the slots fell, and
// the table of ends per vertex is left zeroed (a third frame from elsewhere, then the first again).
TEST(OutlineSegments, TheSameFrameGivesTheSameLinks) {
    const auto mesh = open_mesh(test_file("outline_uv_sphere.emesh", make_uv_sphere(48, 24)));
    OutlineSegments segments;
    segments.attach(mesh->gpu);
    const auto positions = mesh->positions();
    const auto first_frame = frame_for(*mesh, 30.0f, 20.0f, {-1.0f, 1.0f, 1.0f});
    const auto first = extract(segments, *mesh, first_frame, settings_for(CreaseRule::angle, 6.0f));
    expect_well_formed(first, positions);
    ASSERT_GT(first.segments.size(), 40u);
    const auto again = extract(segments, *mesh, first_frame, settings_for(CreaseRule::angle, 6.0f));
    EXPECT_EQ(links_by_end(again), links_by_end(first));
    const auto other_frame = frame_for(*mesh, 200.0f, -40.0f, {1.0f, 0.0f, 0.0f});
    const auto other = extract(segments, *mesh, other_frame, settings_for(CreaseRule::angle, 6.0f));
    expect_well_formed(other, positions);
    frame_for(*mesh, 30.0f, 20.0f, {-1.0f, 1.0f, 1.0f});
    const auto third = extract(segments, *mesh, first_frame, settings_for(CreaseRule::angle, 6.0f));
    EXPECT_EQ(links_by_end(third), links_by_end(first));
    EXPECT_EQ(extracted_edges(third), extracted_edges(first));
}

// A frame that finds more segments than the buffer holds counts them all, stores what fits, and
// links only what it stored.
TEST(OutlineSegments, PastTheCapacitySegmentsAreCountedNotStored) {
    const auto mesh = open_mesh(flat_cube_file());
    OutlineSegments segments(4);
    segments.attach(mesh->gpu);
    const auto frame = frame_for(*mesh, 45.0f, kCornerOnElevation, {1.0f, 1.0f, 1.0f});
    const auto r = extract(segments, *mesh, frame, settings_for(CreaseRule::baked));
    EXPECT_EQ(segments.capacity(), 4u);
    EXPECT_EQ(r.found, 9u);
    ASSERT_EQ(r.segments.size(), 4u);
    for (uint32_t s = 0; s < 4; ++s) {
        EXPECT_TRUE(r.links[s].a == kNone || r.links[s].a / 2 < 4);
        EXPECT_TRUE(r.links[s].b == kNone || r.links[s].b / 2 < 4);
    }
    expect_well_formed(r, mesh->positions());
    GLuint command[4] = {};
    glGetNamedBufferSubData(segments.draw_command(), 0, sizeof(command), command);
    EXPECT_EQ(command[0], 6u * 9u) << "6 vertices a segment found, as the surface strokes count";
    EXPECT_EQ(command[1], 1u);
}

// A posed mesh is read through EDGE from its posed vertices, as the fins read it: the segments
// are the posed shape's (the CPU's pose, anim::pose_mesh), not the rest pose's.
TEST(OutlineSegments, APosedMeshIsReadThroughItsPose) {
    const std::string file = std::string(INKFIN_TESTS_DIR) + "/fuzz/seeds/emesh/animated_cube.emesh";
    make_test_context_current();
    inkfin::LoadedMesh loaded = inkfin::load_mesh(file);
    const emesh::View& view = loaded.view;
    ASSERT_TRUE(view.animated());
    const inkfin::anim::Rig rig = inkfin::anim::Rig::from(view);
    inkfin::Model model = inkfin::Model::open(file);
    inkfin::Renderer renderer(model);
    renderer.resize(64, 64);
    inkfin::OffscreenFramebuffer target(64, 64, 0);
    target.bind();
    const inkfin::GpuMesh& gpu = inkfin::RenderInternals::drawer(renderer).mesh();
    OutlineSegments segments;
    segments.attach(gpu);
    const double duration = view.clips[0].duration;
    int differing_from_rest = 0;
    for (double t : {0.3 * duration, 0.71 * duration}) {
        SCOPED_TRACE("time " + std::to_string(t));
        inkfin::InkSettings look;
        look.clip = 0;
        look.time = t;
        renderer.draw(look, inkfin::orbit_camera(renderer.info(), 30.0f, 20.0f, 64, 64));
        ASSERT_TRUE(gpu.animation.posed);
        const inkfin::anim::PosedMesh cpu = inkfin::anim::pose_mesh(view, inkfin::anim::evaluate(rig, 0, t));
        std::vector<Vec> posed;
        for (const emesh::Vertex& v : cpu.vertices) posed.push_back(to_vec(v.position));
        const auto frame = frame_for(loaded.bbox_center, loaded.radius, 30.0f, 20.0f, {-1.0f, 1.0f, 1.0f}, 0.0f);
        segments.extract(gpu, frame, settings_for(CreaseRule::angle, 30.0f));
        const auto r = segments.read_back();
        const std::set<EdgeKey> drawn = extracted_edges(r);
        expect_same_edges(drawn, classify(view, posed, frame, CreaseRule::angle, 30.0f));
        ASSERT_EQ(r.links.size(), r.segments.size());
        for (const auto& seg : r.segments)
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR((&seg.a.x)[k], posed[seg.edges.x][k], 1e-4 * loaded.radius);
                EXPECT_NEAR((&seg.b.x)[k], posed[seg.edges.z][k], 1e-4 * loaded.radius);
            }
        std::vector<Vec> rest;
        for (size_t v = 0; v < view.vertices.size; ++v) rest.push_back(to_vec(view.vertices[v].position));
        if (drawn != classify(view, rest, frame, CreaseRule::angle, 30.0f).drawn) ++differing_from_rest;
    }
    EXPECT_GT(differing_from_rest, 0) << "the poses tested must show other edges than the rest pose";
}

// Shape simplification (S > 0, a file with SNRM): the silhouettes the fins drop (inside the
// model's picture on the coverage mask, where the smoothed normal faces the viewer) are not
// extracted either. The CPU's answer reads the frame's mask and the edges' smoothed normals back.
TEST(OutlineSegments, TheSimplificationDropsWhatTheFinsDrop) {
    const std::string& file = baked_scan_sphere();
    ASSERT_FALSE(file.empty());
    const auto mesh = open_mesh(file);
    ASSERT_GT(mesh->gpu.smoothed_levels, 0u);
    const auto positions = mesh->positions();
    const auto frame = frame_for(*mesh, 30.0f, 20.0f, {-1.0f, 1.0f, 1.0f});
    inkfin::CoverageMask coverage;
    coverage.attach(mesh->gpu);
    coverage.draw(mesh->gpu, kSize, kSize);
    OutlineSegments segments;
    segments.attach(mesh->gpu);
    const float simplify = 1.0f;
    inkfin::OutlineSettings settings = settings_for(CreaseRule::baked);
    const auto plain = extracted_edges(extract(segments, *mesh, frame, settings));
    settings.simplify = simplify;
    settings.coverage = coverage.texture();
    const auto r = extract(segments, *mesh, frame, settings);
    const auto simplified = extracted_edges(r);
    expect_well_formed(r, positions);

    // The mask and the edges' smoothed normals, as the rule reads them.
    GLint mask_w = 0, mask_h = 0;
    glGetTextureLevelParameteriv(coverage.texture(), 0, GL_TEXTURE_WIDTH, &mask_w);
    glGetTextureLevelParameteriv(coverage.texture(), 0, GL_TEXTURE_HEIGHT, &mask_h);
    std::vector<uint8_t> mask(size_t(mask_w) * mask_h);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(coverage.texture(), 0, GL_RED, GL_UNSIGNED_BYTE, GLsizei(mask.size()), mask.data());
    const emesh::View& view = mesh->view();
    const uint32_t levels = mesh->gpu.smoothed_levels, edges = uint32_t(view.edges.size);
    std::vector<uint32_t> words(size_t(levels) * edges);
    glGetNamedBufferSubData(mesh->gpu.edge_smoothed_normals.get(), 0, GLsizeiptr(words.size() * 4), words.data());
    auto level_normal = [&](uint32_t level, uint32_t e) {  // level >= 1
        float n[3];
        emesh::decode_octahedral(words[size_t(level - 1) * edges + e], n);
        return to_vec(n);
    };
    const double drop_facing = inkfin::simplify_drop_facing(simplify);
    const double eps = 1e-4;
    // covered: 1 or 0, or -1 within rounding of a texel's edge.
    auto covered = [&](double x, double y) {
        const double tx = x * mask_w / kSize, ty = y * mask_h / kSize;
        const double fx = tx - std::floor(tx), fy = ty - std::floor(ty);
        if (std::min({fx, 1 - fx, fy, 1 - fy}) < 1e-3) return -1;
        const int ix = int(std::floor(tx)), iy = int(std::floor(ty));
        if (ix < 0 || iy < 0 || ix >= mask_w || iy >= mask_h) return 0;
        return mask[size_t(iy) * mask_w + ix] > 127 ? 1 : 0;
    };
    Expected expected = classify(view, positions, frame, CreaseRule::baked, 0.0f);
    int dropped = 0;
    for (uint32_t e = 0; e < edges; ++e) {
        const emesh::Edge& edge = view.edges[e];
        const EdgeKey key{edge.v0, edge.v1};
        if (!expected.drawn.count(key) || (edge.flags & emesh::kEdgeAlwaysDraw)) continue;
        const Vec& p0 = positions[edge.v0];
        const uint32_t v3 = edge.v3;
        const Vec to_viewer = sub(to_vec(frame.eye), p0);
        const bool front0 = dot(cross(sub(positions[edge.v1], p0), sub(positions[edge.v2], p0)), to_viewer) > 0;
        const bool front1 = dot(cross(sub(positions[v3], p0), sub(positions[edge.v1], p0)), to_viewer) > 0;
        if (front0 == front1) continue;  // a crease: never dropped
        // simplify.glsl's blend of the edge's own normal (its ends' averaged) through the levels.
        const double position = simplify * levels;
        const uint32_t lower = std::min(uint32_t(std::floor(position)), levels - 1);
        const double t = position - lower;
        const float* n0 = view.evos[e].n0;
        const float* n1 = view.evos[e].n1;
        Vec own = {double(n0[0]) + n1[0], double(n0[1]) + n1[1], double(n0[2]) + n1[2]};
        const double own_len = norm(own);
        own = own_len > 0 ? Vec{own[0] / own_len, own[1] / own_len, own[2] / own_len} : Vec{0, 0, 0};
        const Vec a = lower == 0 ? own : level_normal(lower, e), b = level_normal(lower + 1, e);
        Vec n = {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
        const double len = norm(n);
        n = len > 1e-4 ? Vec{n[0] / len, n[1] / len, n[2] / len} : (t < 0.5 ? a : b);
        const double facing = std::abs(dot(n, to_viewer)) / norm(to_viewer);
        if (std::abs(facing - drop_facing) < eps) {
            expected.uncertain.insert(key);
            continue;
        }
        if (facing <= drop_facing) continue;
        const auto s0 = pixel(frame, p0), s1 = pixel(frame, positions[edge.v1]);
        const double dx = s1[0] - s0[0], dy = s1[1] - s0[1], dl = std::hypot(dx, dy);
        const double ax = dl > 1e-6 ? -dy / dl : 1.0, ay = dl > 1e-6 ? dx / dl : 0.0;
        const double mx = 0.5 * (s0[0] + s1[0]), my = 0.5 * (s0[1] + s1[1]);
        const double reach = 0.5 * settings.line_width_px + 1.0;
        const int plus = covered(mx + reach * ax, my + reach * ay), minus = covered(mx - reach * ax, my - reach * ay);
        if (plus < 0 || minus < 0) {
            expected.uncertain.insert(key);
            continue;
        }
        if (plus && minus) {
            expected.drawn.erase(key);
            ++dropped;
        }
    }
    EXPECT_GT(dropped, 50) << "the view must show bumps' rims for the rule to drop";
    expect_same_edges(simplified, expected);
    EXPECT_LT(expected.uncertain.size(), 20u);
    EXPECT_LT(simplified.size(), plain.size());
}

}  // namespace
}  // namespace inkfin_test
