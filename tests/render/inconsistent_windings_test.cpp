// Outlines of meshes whose windings disagree (edges the bake flags INCONSISTENT): a Moebius
// strip, which no winding can orient, and a sphere with some triangles reversed, baked with
// --keep-orientation. The fins must not depend on how the faces are wound: the strip's outline is
// checked against a CPU computation of its silhouette, boundary and creases (drawn wherever they
// are visible, from either side of the strip), and the reversed sphere's outline against the same
// sphere baked with its windings repaired, in all three fin modes.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "emesh.h"
#include "in_process.h"
#include "render_harness.h"
#include "test_meshes.h"
#include "view_math.h"

namespace inkfin_test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLineWidth = 3.0;
const char* const kModes[3] = {"paper", "pulled", "geometry"};

Vec3 position(const TestMesh& mesh, uint32_t v) {
    const float* p = mesh.vertices[v].position;
    return {p[0], p[1], p[2]};
}

// What inkview's --view and --ortho mean, for a mesh: the projector of view_math.h with the
// bounds SPEC.md defines, and the direction toward the viewer at a point.
struct View {
    ViewProjector project;
    Vec3 eye;
    Vec3 toward;
    Vec3 to_viewer(Vec3 p) const { return project.ortho ? toward : eye - p; }
};

View make_view(const TestMesh& mesh, double azimuth, double elevation, bool ortho) {
    Vec3 lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
    for (uint32_t v = 0; v < mesh.vertices.size(); ++v) {
        const Vec3 p = position(mesh, v);
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    const Vec3 center = 0.5 * (lo + hi);
    double radius = 0;
    for (uint32_t v = 0; v < mesh.vertices.size(); ++v) {
        const Vec3 d = position(mesh, v) - center;
        radius = std::max(radius, std::sqrt(dot(d, d)));
    }
    const double az = azimuth * kPi / 180, el = elevation * kPi / 180;
    const Vec3 toward{std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
    const double distance = radius / 0.9 / std::sin(15.0 * kPi / 180);
    return {{center, radius, azimuth, elevation, 0.9, ortho, 256, 256}, center + distance * toward, toward};
}

struct ExpectedEdge {
    uint32_t a, b;
    uint32_t faces[2];  // the faces that use it (one for a boundary edge: faces[1] = faces[0])
};

// The edges an outline must show, found from the triangles alone: boundary edges, and interior
// edges where the two faces, their normals oriented consistently across the edge (the second
// reversed when both run the edge the same way), face opposite ways as seen from the viewer
// (the silhouette), or meet at more than crease_deg (creases, seen from either side).
std::vector<ExpectedEdge> expected_edges(const TestMesh& mesh, const View& view, double crease_deg) {
    struct Use {
        uint32_t face;
        bool up;  // runs from the smaller vertex to the larger
    };
    std::map<std::pair<uint32_t, uint32_t>, std::vector<Use>> uses;
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = mesh.triangles[t].v[k], b = mesh.triangles[t].v[(k + 1) % 3];
            uses[std::minmax(a, b)].push_back({t, a < b});
        }
    auto normal = [&](uint32_t t) {
        const uint32_t* v = mesh.triangles[t].v;
        return cross(position(mesh, v[1]) - position(mesh, v[0]), position(mesh, v[2]) - position(mesh, v[0]));
    };
    std::vector<ExpectedEdge> out;
    for (const auto& [pair, list] : uses) {
        if (list.size() == 1) {
            out.push_back({pair.first, pair.second, {list[0].face, list[0].face}});
            continue;
        }
        const Vec3 n0 = normal(list[0].face);
        Vec3 n1 = normal(list[1].face);
        if (list[0].up == list[1].up) n1 = -1.0 * n1;
        const Vec3 seen = view.to_viewer(position(mesh, pair.first));
        const bool silhouette = (dot(n0, seen) > 0) != (dot(n1, seen) > 0);
        const double cosine = dot(n0, n1) / std::sqrt(dot(n0, n0) * dot(n1, n1));
        const bool crease = crease_deg >= 0 && cosine < std::cos(crease_deg * kPi / 180);
        if (silhouette || crease) out.push_back({pair.first, pair.second, {list[0].face, list[1].face}});
    }
    return out;
}

// Whether the segment from p toward the viewer meets a triangle other than `skip` (Moeller and
// Trumbore's ray-triangle test), i.e. whether the surface hides p.
bool hidden(const TestMesh& mesh, const View& view, Vec3 p, const uint32_t skip[2]) {
    const Vec3 to = view.to_viewer(p);
    const double reach = view.project.ortho ? 1e30 : 1.0;  // perspective: up to the eye
    const Vec3 dir = view.project.ortho ? (1.0 / std::sqrt(dot(to, to))) * to : to;
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        if (t == skip[0] || t == skip[1]) continue;
        const uint32_t* v = mesh.triangles[t].v;
        const Vec3 a = position(mesh, v[0]), e1 = position(mesh, v[1]) - a, e2 = position(mesh, v[2]) - a;
        const Vec3 h = cross(dir, e2);
        const double det = dot(e1, h);
        if (std::abs(det) < 1e-14) continue;
        const Vec3 s = p - a;
        const double u = dot(s, h) / det;
        if (u < 0 || u > 1) continue;
        const Vec3 q = cross(s, e1);
        const double w = dot(dir, q) / det;
        if (w < 0 || u + w > 1) continue;
        const double along = dot(e2, q) / det;
        if (along > 1e-6 && along < reach) return true;
    }
    return false;
}

// The outline drawn is the expected one: every ink pixel near an expected edge, and ink along
// every stretch of an expected edge that is visible with a margin (the point and its neighbours
// two pixels away along the edge).
void expect_outline(const TestMesh& mesh, const View& view, double crease_deg, const Picture& p) {
    ASSERT_EQ(p.width, 256);
    const std::vector<ExpectedEdge> edges = expected_edges(mesh, view, crease_deg);
    std::vector<std::array<Pixel, 2>> segments;
    for (const ExpectedEdge& e : edges) segments.push_back({view.project(position(mesh, e.a)), view.project(position(mesh, e.b))});
    long ink = 0, stray = 0;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) {
            if (!p.is_ink(x, y)) continue;
            ++ink;
            double nearest = 1e9;
            for (const auto& s : segments) nearest = std::min(nearest, distance_to_segment({x + 0.5, y + 0.5}, s[0], s[1]));
            stray += nearest > kLineWidth / 2 + 1.5;
        }
    EXPECT_GT(ink, 500);
    EXPECT_EQ(stray, 0) << "ink away from every silhouette, boundary and crease edge";
    long checked = 0, missing = 0;
    for (size_t i = 0; i < edges.size(); ++i) {
        const Vec3 a = position(mesh, edges[i].a), b = position(mesh, edges[i].b);
        const double length_px = std::hypot(segments[i][1].x - segments[i][0].x, segments[i][1].y - segments[i][0].y);
        if (length_px < 12) continue;  // seen end-on: its ends' caps are all there is
        const int steps = int(length_px / 3);
        const double margin = 2.0 / length_px;
        for (int s = 1; s < steps; ++s) {
            const double t = double(s) / steps;
            if (t < 0.15 || t > 0.85) continue;  // away from the corners, where other faces meet
            bool visible = true;
            for (double dt : {-margin, 0.0, margin}) visible = visible && !hidden(mesh, view, a + (t + dt) * (b - a), edges[i].faces);
            if (!visible) continue;
            const Pixel q = view.project(a + t * (b - a));
            bool found = false;
            for (int dy = -1; dy <= 1 && !found; ++dy)
                for (int dx = -1; dx <= 1 && !found; ++dx) found = p.is_ink(int(std::floor(q.x)) + dx, int(std::floor(q.y)) + dy);
            ++checked;
            missing += !found;
        }
    }
    EXPECT_GT(checked, 100);
    EXPECT_EQ(missing, 0) << "visible points of silhouette, boundary or crease edges without ink, of " << checked;
}

Picture render_outline(const std::string& mesh, const char* mode, const std::string& view, bool ortho,
                       double crease_deg, const std::string& name) {
    std::vector<std::string> args = {"--size", "256x256", "--passes", "outline", "--strokes", "segments", "--fins", mode,
                                     "--view", view, "--line-width", "3"};
    if (ortho) args.push_back("--ortho");
    // A negative crease angle: silhouettes and boundaries alone.
    if (crease_deg >= 0) args.insert(args.end(), {"--crease-angle", std::to_string(crease_deg)});
    else args.insert(args.end(), {"--creases", "off"});
    return draw_in_process(mesh, args, name + "_" + mode + ".png");
}

const TestMesh& moebius() {
    static const TestMesh mesh = make_moebius_strip(24, 2, 0.4);
    return mesh;
}

const std::string& moebius_file() {
    static const std::string path = [] {
        const std::string file = scratch_dir() + "moebius.emesh";
        write_emesh(file, moebius());
        return file;
    }();
    return path;
}

TEST(InconsistentWindings, TheMoebiusStripFileFlagsItsSeam) {
    const std::vector<uint8_t> bytes = to_emesh_bytes(moebius());
    emesh::View view;
    ASSERT_FALSE(emesh::open(bytes.data(), bytes.size(), view));
    long inconsistent = 0;
    for (size_t e = 0; e < view.edges.size; ++e) inconsistent += (view.edges.data[e].flags & emesh::kEdgeInconsistent) != 0;
    EXPECT_EQ(inconsistent, 2) << "the two edges across the seam";
}

struct StripView {
    const char* view;
    double azimuth, elevation;
    bool ortho;
};
const StripView kStripViews[] = {{"30,20", 30, 20, true}, {"200,35", 200, 35, true}, {"-70,25", -70, 25, false}};

TEST(InconsistentWindings, MoebiusStripSilhouetteAndBoundary) {
    for (const StripView& v : kStripViews)
        for (const char* mode : kModes) {
            SCOPED_TRACE(std::string(mode) + " fins, view " + v.view + (v.ortho ? " ortho" : " perspective"));
            const View view = make_view(moebius(), v.azimuth, v.elevation, v.ortho);
            expect_outline(moebius(), view, -1, render_outline(moebius_file(), mode, v.view, v.ortho, -1, "moebius"));
        }
}

// The strip's every side shows somewhere, so its creases are drawn from both sides.
TEST(InconsistentWindings, MoebiusStripCreasesFromBothSides) {
    for (const StripView& v : kStripViews)
        for (const char* mode : kModes) {
            SCOPED_TRACE(std::string(mode) + " fins, view " + v.view + (v.ortho ? " ortho" : " perspective"));
            const View view = make_view(moebius(), v.azimuth, v.elevation, v.ortho);
            expect_outline(moebius(), view, 12, render_outline(moebius_file(), mode, v.view, v.ortho, 12, "moebius_creases"));
        }
}

// The UV sphere (16 x 8) with every third triangle reversed, as an OBJ for inkbake.
std::string reversed_sphere_obj() {
    TestMesh sphere = make_uv_sphere(16, 8);
    for (size_t t = 0; t < sphere.triangles.size(); t += 3) std::swap(sphere.triangles[t].v[1], sphere.triangles[t].v[2]);
    const std::string obj = scratch_dir() + "reversed_sphere.obj";
    write_obj(obj, {sphere});
    return obj;
}

std::string bake(const std::string& obj, const std::string& name, const std::vector<std::string>& options) {
    const std::string out = scratch_dir() + name + ".emesh";
    std::vector<std::string> args = {obj, "-o", out, "-q", "--crease-angle", "15"};
    args.insert(args.end(), options.begin(), options.end());
    const RunResult run = run_program(inkbake_path(), args);
    EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
    return out;
}

std::vector<uint8_t> read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Pixels of `a`'s ink farther than 1.5 pixels from any ink of `b`.
long ink_away_from(const Picture& a, const Picture& b) {
    long away = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (!a.is_ink(x, y)) continue;
            bool near = false;
            for (int dy = -1; dy <= 1 && !near; ++dy)
                for (int dx = -1; dx <= 1 && !near; ++dx) near = b.is_ink(x + dx, y + dy);
            away += !near;
        }
    return away;
}

TEST(InconsistentWindings, KeptWindingsGiveTheRepairedOutline) {
    if (!file_exists(inkbake_path())) GTEST_SKIP() << "inkbake is not built";
    const std::string obj = reversed_sphere_obj();
    const std::string kept = bake(obj, "reversed_kept", {"--keep-orientation"});
    const std::string repaired = bake(obj, "reversed_repaired", {});
    // The files differ as they should: windings kept (many INCONSISTENT edges) or repaired
    // (none); the bake's CREASE flags, which compare the faces oriented alike, agree edge by edge.
    const std::vector<uint8_t> kept_bytes = read_bytes(kept), repaired_bytes = read_bytes(repaired);
    emesh::View k, r;
    ASSERT_FALSE(emesh::open(kept_bytes.data(), kept_bytes.size(), k));
    ASSERT_FALSE(emesh::open(repaired_bytes.data(), repaired_bytes.size(), r));
    ASSERT_EQ(k.edges.size, r.edges.size);
    long inconsistent_kept = 0, inconsistent_repaired = 0, creases = 0, crease_disagreements = 0;
    for (size_t e = 0; e < k.edges.size; ++e) {
        inconsistent_kept += (k.edges.data[e].flags & emesh::kEdgeInconsistent) != 0;
        inconsistent_repaired += (r.edges.data[e].flags & emesh::kEdgeInconsistent) != 0;
        creases += (r.edges.data[e].flags & emesh::kEdgeCrease) != 0;
        crease_disagreements += (k.edges.data[e].flags & emesh::kEdgeCrease) != (r.edges.data[e].flags & emesh::kEdgeCrease);
    }
    EXPECT_GT(inconsistent_kept, 100);
    EXPECT_EQ(inconsistent_repaired, 0);
    EXPECT_GT(creases, 100);
    EXPECT_EQ(crease_disagreements, 0);

    for (const char* mode : kModes) {
        for (const char* view : {"30,20", "160,-40"}) {
            SCOPED_TRACE(std::string(mode) + " fins, view " + view);
            // Silhouettes only: the same pixels.
            const Picture a = render_outline(kept, mode, view, false, -1, "kept");
            const Picture b = render_outline(repaired, mode, view, false, -1, "repaired");
            ASSERT_EQ(a.width, 256);
            ASSERT_EQ(b.width, 256);
            EXPECT_EQ(count_differing(a, b, 0), 0);
            // With creases: the same lines. The kept file draws creases from both sides, so a
            // back crease may pass the depth test within a pixel of the silhouette, where the
            // fill's polygon offset is largest: a few pixels at the rim's edge, no line of its own.
            const Picture c = render_outline(kept, mode, view, false, 20, "kept_creases");
            const Picture d = render_outline(repaired, mode, view, false, 20, "repaired_creases");
            ASSERT_EQ(c.width, 256);
            ASSERT_EQ(d.width, 256);
            long ink = 0;
            for (int y = 0; y < d.height; ++y)
                for (int x = 0; x < d.width; ++x) ink += d.is_ink(x, y);
            EXPECT_GT(ink, 3000);
            EXPECT_EQ(ink_away_from(d, c), 0) << "lines of the repaired file missing from the kept one";
            EXPECT_EQ(ink_away_from(c, d), 0) << "lines in the kept file that the repaired one has not";
            EXPECT_LE(count_differing(c, d, 0), ink / 200);
        }
    }
}

}  // namespace
}  // namespace inkfin_test
