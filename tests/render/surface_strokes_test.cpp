// The strokes that follow the surface (issue 4): `shadow` (the zero set of per-vertex
// n.l - alpha, interpolated along the edges) and `smooth-silhouette` (of n.v), on a coarse
// icosphere where the paper's edge-based lines visibly miss, against what geometry predicts.
// Under --ortho --view 0,0 with vertex normals equal to positions, n.l - alpha = x - alpha is
// linear along every edge, so the interpolated zero set lies exactly on the plane x = alpha and
// its image is the line x = alpha * R (R = 0.9 * H / 2, the contract's disk).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "baked_meshes.h"
#include "in_process.h"
#include "render_harness.h"
#include "test_meshes.h"
#include "view_math.h"

namespace inkfin_test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSize = 256;
constexpr double kRadius = 0.9 * kSize / 2;  // the disk's radius in pixels
constexpr double kCenter = kSize / 2.0;
constexpr double kAlpha = 0.5;
constexpr double kLineX = kCenter + kAlpha * kRadius;  // the analytic terminator, in pixels

const std::string& coarse_sphere_file() {
    static const std::string path = [] {
        std::string file = scratch_dir() + "icosphere320.emesh";
        write_emesh(file, make_icosphere(2));
        return file;
    }();
    return path;
}

Picture render(const std::string& mesh, const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> look = {"--size", "256x256", "--background", "ff0000"};
    look.insert(look.end(), extra.begin(), extra.end());
    return draw_in_process(mesh, look, name);
}

const std::vector<std::string> kSideLight = {"--ortho", "--view", "0,0", "--light", "1,0,0", "--alpha", "0.5"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& extra) {
    base.insert(base.end(), extra.begin(), extra.end());
    return base;
}

bool is_black(const Picture& p, int x, int y) {
    const uint8_t* c = p.at(x, y);
    return c[0] == 0 && c[1] == 0 && c[2] == 0;
}
bool is_gray(const Picture& p, int x, int y) {
    const uint8_t* c = p.at(x, y);
    return c[0] == c[1] && c[1] == c[2] && c[0] >= 150;
}

// The rows the visible terminator x = alpha crosses, keeping 3 px from the rim.
int terminator_half_height() { return int(std::sqrt(1 - kAlpha * kAlpha) * kRadius) - 3; }

// How far the paper's edge-based terminator (the mesh edges whose endpoints' f differ in sign,
// drawn along the edge) lies from the analytic line, in pixels: worst, and the share of rows
// whose edge line lies within 1.5 px.
void edge_based_terminator_error(const TestMesh& mesh, double& worst_px, double& rows_within) {
    worst_px = 0;
    std::vector<double> row_worst(kSize, -1);
    for (const auto& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            const auto& a = mesh.vertices[t.v[k]];
            const auto& b = mesh.vertices[t.v[(k + 1) % 3]];
            if ((a.position[0] >= kAlpha) == (b.position[0] >= kAlpha)) continue;
            if (a.position[2] + b.position[2] < 0) continue;  // the hidden half
            for (int s = 0; s <= 20; ++s) {
                const double u = s / 20.0;
                const double x = a.position[0] + u * (b.position[0] - a.position[0]);
                const double y = a.position[1] + u * (b.position[1] - a.position[1]);
                const double d = std::abs(kCenter + x * kRadius - kLineX);
                worst_px = std::max(worst_px, d);
                const int row = int(kCenter - y * kRadius);
                if (row >= 0 && row < kSize) row_worst[row] = std::max(row_worst[row], d);
            }
        }
    }
    int rows = 0, within = 0;
    for (int y = int(kCenter) - terminator_half_height(); y <= int(kCenter) + terminator_half_height(); ++y) {
        ++rows;
        within += row_worst[y] >= 0 && row_worst[y] <= 1.5;
    }
    rows_within = double(within) / rows;
}

TEST(ShadowStroke, CoarseSphereStrokeLiesOnTheAnalyticLine) {
    const Picture p = render(coarse_sphere_file(), with(kSideLight, {"--passes", "shadow", "--line-width", "2"}),
                             "shadow_coarse.png");
    ASSERT_EQ(p.width, kSize);
    double worst = 0;
    long ink = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            if (p.is_ink(x, y)) {
                ++ink;
                worst = std::max(worst, std::abs(x + 0.5 - kLineX));
            }
    int rows = 0, rows_with_ink = 0;
    for (int y = int(kCenter) - terminator_half_height(); y <= int(kCenter) + terminator_half_height(); ++y) {
        ++rows;
        bool found = false;
        for (int x = 0; x < kSize && !found; ++x) found = p.is_ink(x, y);
        rows_with_ink += found;
    }
    const double present = double(rows_with_ink) / rows;
    double edge_worst = 0, edge_rows = 0;
    edge_based_terminator_error(make_icosphere(2), edge_worst, edge_rows);
    std::printf("[ shadow   ] 320-triangle icosphere, line x = 0.5 R at %.1f px: smooth stroke worst %.2f px, "
                "on %.1f%% of rows; edge-based (paper) worst %.2f px, within 1.5 px on %.1f%% of rows\n",
                kLineX, worst, 100 * present, edge_worst, 100 * edge_rows);
    EXPECT_GT(ink, 100);
    EXPECT_LE(worst, 1.5) << "stroke pixels off the line x = alpha";
    EXPECT_GE(present, 0.95) << "rows the terminator crosses without a stroke";
    EXPECT_GT(edge_worst, 3 * worst) << "the coarse sphere should show the edge-based method's error";
}

struct ScreenSegment {
    Pixel a, b;
};

float float_of_bits(const std::string& hex) {
    const uint32_t bits = uint32_t(std::stoul(hex, nullptr, 16));
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// The segments of one pass that the GPU extracted (--dump-segments), on the image, where the unit sphere
// about the origin shows them (at least one end on its visible side).
std::vector<ScreenSegment> visible_segments(const std::string& dump, const std::string& wanted_pass,
                                            const ViewProjector& project) {
    const double az = project.azimuth_deg * kPi / 180, el = project.elevation_deg * kPi / 180;
    const Vec3 toward{std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
    const Vec3 eye = (1 / project.fit / std::sin(15 * kPi / 180)) * toward;
    auto visible = [&](Vec3 p) { return project.ortho ? dot(p, toward) > 0 : dot(p, eye - p) > 0; };
    std::vector<ScreenSegment> segments;
    std::ifstream in(dump);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::string pass, v[8];
        uint32_t edge[4];
        fields >> pass >> edge[0] >> edge[1] >> edge[2] >> edge[3];
        for (auto& f : v) fields >> f;
        if (!fields || pass != wanted_pass) continue;
        const Vec3 a{float_of_bits(v[0]), float_of_bits(v[1]), float_of_bits(v[2])};
        const Vec3 b{float_of_bits(v[4]), float_of_bits(v[5]), float_of_bits(v[6])};
        if (visible(a) || visible(b)) segments.push_back({project(a), project(b)});
    }
    return segments;
}

// The ink's center along 720 rays from the disk's center; `worst` its largest distance from R.
void ray_centers(const Picture& p, double& worst, int& rays_without_ink) {
    worst = 0;
    rays_without_ink = 0;
    for (int ray = 0; ray < 720; ++ray) {
        const double angle = 2.0 * kPi * ray / 720;
        double sum = 0;
        int count = 0;
        for (double r = kRadius - 8; r <= kRadius + 8; r += 0.25) {
            if (p.is_ink(int(std::floor(kCenter + r * std::cos(angle))), int(std::floor(kCenter - r * std::sin(angle))))) {
                sum += r;
                ++count;
            }
        }
        if (count == 0) {
            ++rays_without_ink;
            continue;
        }
        // Pixel centers sit half a pixel inside the floor() sample on average.
        worst = std::max(worst, std::abs(sum / count - kRadius));
    }
}

// The paper's silhouette: the edges between a face toward the viewer (+Z, ortho) and one away,
// drawn straight; how far inside the circle (in pixels) they sag at the worst.
double edge_fin_silhouette_error(const TestMesh& mesh) {
    std::map<std::pair<uint32_t, uint32_t>, std::vector<bool>> facing;  // per edge: its faces toward +Z?
    for (const auto& t : mesh.triangles) {
        const auto& p0 = mesh.vertices[t.v[0]].position;
        const auto& p1 = mesh.vertices[t.v[1]].position;
        const auto& p2 = mesh.vertices[t.v[2]].position;
        const double nz = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]);
        for (int k = 0; k < 3; ++k) {
            auto key = std::minmax(t.v[k], t.v[(k + 1) % 3]);
            facing[{key.first, key.second}].push_back(nz > 0);
        }
    }
    double worst = 0;
    for (const auto& [edge, faces] : facing) {
        if (faces.size() != 2 || faces[0] == faces[1]) continue;
        const auto& a = mesh.vertices[edge.first].position;
        const auto& b = mesh.vertices[edge.second].position;
        for (int s = 0; s <= 20; ++s) {
            const double u = s / 20.0;
            const double r = std::hypot(a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]));
            worst = std::max(worst, (1 - r) * kRadius);
        }
    }
    return worst;
}

TEST(SmoothSilhouette, CoarseSphereFollowsTheTrueCircle) {
    const std::vector<std::string> view = {"--ortho", "--view", "0,0", "--line-width", "2"};
    const std::string dump = scratch_dir() + "silhouette_coarse.txt";
    const Picture smooth = render(coarse_sphere_file(), with(view, {"--passes", "smooth-silhouette", "--dump-segments", dump}),
                                  "silhouette_coarse.png");
    // The line itself (the extracted polyline on the curved surface), sampled along every piece.
    double line_worst = 0;
    for (const ScreenSegment& s : visible_segments(dump, "smooth-silhouette", {{0, 0, 0}, 1, 0, 0, 0.9, true, kSize, kSize}))
        for (int k = 0; k <= 10; ++k) {
            const double u = k / 10.0;
            const double r = std::hypot(s.a.x + u * (s.b.x - s.a.x) - kCenter, s.a.y + u * (s.b.y - s.a.y) - kCenter);
            line_worst = std::max(line_worst, std::abs(r - kRadius));
        }
    const Picture fins = render(coarse_sphere_file(), with(view, {"--passes", "outline"}), "outline_coarse.png");
    ASSERT_EQ(smooth.width, kSize);
    ASSERT_EQ(fins.width, kSize);
    double smooth_worst = 0, fins_worst = 0;
    int smooth_gaps = 0, fins_gaps = 0;
    ray_centers(smooth, smooth_worst, smooth_gaps);
    ray_centers(fins, fins_worst, fins_gaps);
    long stray = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            stray += smooth.is_ink(x, y) && std::abs(std::hypot(x + 0.5 - kCenter, y + 0.5 - kCenter) - kRadius) > 2.5;
    const double fin_geometry = edge_fin_silhouette_error(make_icosphere(2));
    std::printf("[ contour  ] 320-triangle icosphere, circle r = %.1f px: smooth-silhouette line worst %.2f px off "
                "(its ink's center %.2f px); edge fins (outline) ink center worst %.2f px off, their edges up to %.2f px inside the circle "
                "(r(1 - cos(pi/n)) for this mesh's silhouette polygon)\n",
                kRadius, line_worst, smooth_worst, fins_worst, fin_geometry);
    EXPECT_LE(line_worst, 0.5) << "the extracted silhouette strays from the circle";
    EXPECT_EQ(smooth_gaps, 0) << "directions where the smooth silhouette has a gap";
    EXPECT_EQ(stray, 0) << "smooth-silhouette ink away from the circle";
    EXPECT_LE(smooth_worst, 1.5);
    EXPECT_GT(fins_worst, smooth_worst);
    EXPECT_GT(fin_geometry, 1.5) << "the coarse mesh should show the edge fins' error";
}

// The fill's black region ends on the stroke's center line: every black-to-gray step along a
// row lies within 1 px of the extracted segments (the stroke's center, read back from the GPU),
// and every row the visible segments cross has such a step within 1 px of the crossing.
void expect_fill_meets_stroke(const std::string& mesh, const std::vector<std::string>& look,
                              const ViewProjector& project, const std::string& name) {
    const std::string dump = scratch_dir() + name + "_segments.txt";
    const Picture fill = render(mesh, with(look, {"--passes", "fill"}), name + "_fill.png");
    const Picture stroke =
        render(mesh, with(look, {"--passes", "shadow", "--line-width", "2", "--dump-segments", dump}), name + "_stroke.png");
    ASSERT_EQ(fill.width, kSize);
    ASSERT_EQ(stroke.width, kSize);
    const std::vector<ScreenSegment> segments = visible_segments(dump, "shadow", project);
    ASSERT_GT(segments.size(), 10u);
    std::vector<std::vector<double>> steps(kSize);  // per row: x of each black/gray step
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x + 1 < kSize; ++x)
            if ((is_black(fill, x, y) && is_gray(fill, x + 1, y)) || (is_gray(fill, x, y) && is_black(fill, x + 1, y)))
                steps[y].push_back(x + 1.0);
    long step_count = 0, steps_off = 0;
    double worst_step = 0;
    for (int y = 0; y < kSize; ++y)
        for (double x : steps[y]) {
            double nearest = 1e9;
            for (const ScreenSegment& s : segments) nearest = std::min(nearest, distance_to_segment({x, y + 0.5}, s.a, s.b));
            ++step_count;
            worst_step = std::max(worst_step, nearest);
            steps_off += nearest > 1.0;
            if (nearest > 1.0) std::printf("  fill step at %.1f,%.1f: %.2f px from the stroke\n", x, y + 0.5, nearest);
        }
    // Where the visible segments cross each row's center line. Two crossings closer than a pixel
    // bound a sliver of light or shadow thinner than a pixel (the ragged noise makes some), which
    // no pixel center falls in; the fill cannot show those.
    std::vector<std::vector<double>> crossing_x(kSize);
    for (const ScreenSegment& s : segments) {
        for (int y = 0; y < kSize; ++y) {
            const double row = y + 0.5;
            if ((s.a.y - row) * (s.b.y - row) > 0 || s.a.y == s.b.y) continue;
            const double x = s.a.x + (row - s.a.y) / (s.b.y - s.a.y) * (s.b.x - s.a.x);
            crossing_x[y].push_back(x);
        }
    }
    long crossings = 0, crossings_off = 0, slivers = 0;
    double worst_crossing = 0;
    for (int y = 0; y < kSize; ++y) {
        std::vector<double>& xs = crossing_x[y];
        std::sort(xs.begin(), xs.end());
        for (size_t i = 0; i < xs.size(); ++i) {
            const bool sliver = (i > 0 && xs[i] - xs[i - 1] < 1.0) || (i + 1 < xs.size() && xs[i + 1] - xs[i] < 1.0);
            if (sliver) {
                ++slivers;
                continue;
            }
            const double from_center = std::hypot(xs[i] - project.width / 2.0, y + 0.5 - project.height / 2.0);
            if (from_center > kRadius - 3) continue;  // the rim: the black meets the paper there
            double nearest = 1e9;
            for (double t : steps[y]) nearest = std::min(nearest, std::abs(t - xs[i]));
            ++crossings;
            worst_crossing = std::max(worst_crossing, nearest);
            crossings_off += nearest > 1.0;
            if (nearest > 1.0) std::printf("  stroke crosses row %d at %.2f: fill step %.2f px away\n", y, xs[i], nearest);
        }
    }
    std::printf("[ agree    ] %s: %ld fill steps, worst %.2f px from the stroke's center line; %ld row crossings, "
                "worst %.2f px from a fill step (%ld more in sub-pixel slivers)\n",
                name.c_str(), step_count, worst_step, crossings, worst_crossing, slivers);
    EXPECT_GT(step_count, 100);
    EXPECT_GT(crossings, 100);
    EXPECT_EQ(steps_off, 0) << "fill shadow edges more than 1 px from the stroke";
    EXPECT_EQ(crossings_off, 0) << "stroke crossings with no fill shadow edge within 1 px";
}

TEST(FillAgreesWithShadow, CoarseSphereSideLight) {
    expect_fill_meets_stroke(coarse_sphere_file(), kSideLight, {{0, 0, 0}, 1, 0, 0, 0.9, true, kSize, kSize},
                             "agree_side");
}

TEST(FillAgreesWithShadow, CoarseSpherePerspectiveObliqueLight) {
    expect_fill_meets_stroke(coarse_sphere_file(), {"--view", "30,20", "--light", "1,0.4,0.3", "--alpha", "0.3"},
                             {{0, 0, 0}, 1, 30, 20, 0.9, false, kSize, kSize}, "agree_oblique");
}

// Simplification rewrites the normals both read (issue 13). The unit sphere with its normals
// tilted at random by about 15 degrees per vertex (positions exact, so what is visible is the
// analytic sphere's front), baked with --simplify: the blended normals differ most from the
// file's there, and fill and stroke still agree at every amount.
const std::string& sphere_with_noisy_normals_file() {
    static const std::string path = [] {
        const TestMesh sphere = make_uv_sphere(96, 48);
        std::string obj;
        char line[160];
        uint32_t state = 12345u;  // a fixed linear congruential sequence: the same file every run
        auto jitter = [&] {
            state = state * 1664525u + 1013904223u;
            return (double(state >> 8) / double(1u << 24) - 0.5) * 0.5;
        };
        for (const emesh::Vertex& v : sphere.vertices) {
            std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", v.position[0], v.position[1], v.position[2]);
            obj += line;
        }
        for (const emesh::Vertex& v : sphere.vertices) {
            const double n[3] = {v.normal[0] + jitter(), v.normal[1] + jitter(), v.normal[2] + jitter()};
            std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", n[0], n[1], n[2]);
            obj += line;
        }
        for (const emesh::Triangle& t : sphere.triangles) {
            std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", t.v[0] + 1, t.v[0] + 1, t.v[1] + 1, t.v[1] + 1,
                          t.v[2] + 1, t.v[2] + 1);
            obj += line;
        }
        const std::string obj_path = scratch_dir() + "sphere_noisy_normals.obj";
        std::ofstream(obj_path) << obj;
        const std::string out = scratch_dir() + "sphere_noisy_normals.emesh";
        const RunResult run = run_program(inkbake_path(), {obj_path, "-o", out, "-q", "--simplify"});
        if (run.exit_code != 0) {
            ADD_FAILURE() << run.stderr_text;
            return std::string();
        }
        return out;
    }();
    return path;
}

TEST(FillAgreesWithShadow, NoisyNormalsAtEverySimplification) {
    if (!file_exists(inkbake_path())) GTEST_SKIP() << "inkbake is not built";
    ASSERT_FALSE(sphere_with_noisy_normals_file().empty());
    for (const char* amount : {"0", "0.3", "0.5", "1"})
        expect_fill_meets_stroke(sphere_with_noisy_normals_file(), with(kSideLight, {"--simplify", amount}),
                                 {{0, 0, 0}, 1, 0, 0, 0.9, true, kSize, kSize}, std::string("agree_simplify_") + amount);
}

TEST(FillAgreesWithShadow, RaggedFineSphere) {
    expect_fill_meets_stroke(sphere_file(), with(kSideLight, {"--ragged", "0.2,0.1"}),
                             {{0, 0, 0}, 1, 0, 0, 0.9, true, kSize, kSize}, "agree_ragged");
}

// --dump-segments: the GPU's segments, checked on the CPU. Every crossed edge inside a mesh is
// used by exactly the two segments of its two triangles, and they store the same point, bit for
// bit (and the same stroke parameter), so chains meet with no gap or overlap; a crossing on a
// boundary edge is used once, and flagged as the free end where the stroke tapers off.
void expect_chains_meet(const std::string& mesh, const std::vector<std::string>& look, const std::string& name,
                        bool expect_free_ends = false) {
    const std::string dump = scratch_dir() + name + ".txt";
    const std::string out = scratch_dir() + name + ".png";
    std::vector<std::string> args = {mesh, "--headless", "-o", out, "--size", "256x256", "--passes",
                                     "shadow,smooth-silhouette", "--dump-segments", dump};
    args.insert(args.end(), look.begin(), look.end());
    RunResult run = run_inkview(args);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    struct Joint {
        std::vector<std::string> points;  // one per segment end at this joint
        int free_flags = 0;
    };
    std::map<std::string, std::map<std::pair<uint32_t, uint32_t>, Joint>> joints;
    std::map<std::string, int> segments;
    std::ifstream in(dump);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::string pass, a[4], b[4];
        uint32_t a_lo, a_hi, b_lo, b_hi, free_ends;
        fields >> pass >> a_lo >> a_hi >> b_lo >> b_hi;
        for (auto& v : a) fields >> v;
        for (auto& v : b) fields >> v;
        fields >> free_ends;
        ASSERT_TRUE(bool(fields)) << line;
        EXPECT_LT(a_lo, a_hi);
        EXPECT_LT(b_lo, b_hi);
        EXPECT_FALSE(a_lo == b_lo && a_hi == b_hi) << "a segment from an edge to itself: " << line;
        Joint& ja = joints[pass][{a_lo, a_hi}];
        ja.points.push_back(a[0] + a[1] + a[2] + a[3]);
        ja.free_flags += (free_ends & 1) != 0;
        Joint& jb = joints[pass][{b_lo, b_hi}];
        jb.points.push_back(b[0] + b[1] + b[2] + b[3]);
        jb.free_flags += (free_ends & 2) != 0;
        ++segments[pass];
    }
    for (const char* pass : {"shadow", "smooth-silhouette"}) {
        SCOPED_TRACE(pass);
        EXPECT_GT(segments[pass], 20);
        long wrong_use = 0, differ = 0, free_ends = 0;
        for (const auto& [edge, joint] : joints[pass]) {
            const bool free_end = joint.points.size() == 1 && joint.free_flags == 1;
            const bool shared = joint.points.size() == 2 && joint.free_flags == 0;
            wrong_use += !free_end && !shared;
            free_ends += free_end;
            for (const std::string& p : joint.points) differ += p != joint.points[0];
        }
        std::printf("[ chains   ] %s %s: %d segments, %zu joints (%ld free ends), %ld neither shared by exactly two nor "
                    "a flagged free end, %ld not bit-identical\n",
                    name.c_str(), pass, segments[pass], joints[pass].size(), free_ends, wrong_use, differ);
        EXPECT_EQ(wrong_use, 0) << "crossing points not used by exactly two segments (or once, at a boundary)";
        EXPECT_EQ(differ, 0) << "shared crossing points that differ";
        if (expect_free_ends) EXPECT_GT(free_ends, 0);
        else EXPECT_EQ(free_ends, 0);
    }
}

// A sphere with its top cut off: an open mesh whose rim ends the strokes.
const std::string& open_bowl_file() {
    static const std::string path = [] {
        TestMesh sphere = make_uv_sphere(24, 12), bowl;
        bowl.vertices = sphere.vertices;
        for (const auto& t : sphere.triangles) {
            double y = 0;
            for (uint32_t v : t.v) y += sphere.vertices[v].position[1] / 3;
            if (y < 0.5) bowl.triangles.push_back(t);
        }
        std::string file = scratch_dir() + "open_bowl.emesh";
        write_emesh(file, bowl);
        return file;
    }();
    return path;
}

TEST(StrokeContinuity, OpenMeshStrokesEndOnTheBoundary) {
    expect_chains_meet(open_bowl_file(), {"--view", "20,10", "--light", "1,0.3,0.2", "--alpha", "0.2"}, "chains_bowl",
                       /*expect_free_ends=*/true);
}

TEST(StrokeContinuity, SpotChainsMeetExactly) {
    if (baked_spot().empty()) GTEST_SKIP() << "inkbake or samples/spot.obj not available";
    expect_chains_meet(baked_spot(), {"--view", "140,20", "--light", "-1,1,1"}, "chains_spot");
}

TEST(StrokeContinuity, SpotRaggedChainsMeetExactly) {
    if (baked_spot().empty()) GTEST_SKIP() << "inkbake or samples/spot.obj not available";
    expect_chains_meet(baked_spot(), {"--view", "40,-10", "--light", "1,0.5,0.2", "--ragged", "0.3,0.05"},
                       "chains_spot_ragged");
}

TEST(StrokeContinuity, CoarseSphereChainsMeetExactly) {
    expect_chains_meet(coarse_sphere_file(), {"--view", "10,30", "--light", "0.3,1,0.2", "--alpha", "0.2"},
                       "chains_coarse");
}

// Where the fill's black region ends along each row (its first gray pixel after black); -1 when none.
std::vector<int> black_edge_per_row(const Picture& p) {
    std::vector<int> edges(p.height, -1);
    for (int y = 0; y < p.height; ++y)
        for (int x = 1; x < p.width && edges[y] < 0; ++x)
            if (is_black(p, x - 1, y) && is_gray(p, x, y)) edges[y] = x;
    return edges;
}

TEST(RaggedTerminator, RaggedRepeatableAndFixedToTheSurface) {
    const std::vector<std::string> ragged = {"--passes", "fill", "--ragged", "0.2,0.1", "--ortho", "--alpha", "0.5"};
    const Picture a = render(sphere_file(), with(ragged, {"--view", "0,0", "--light", "1,0,0"}), "ragged_a.png");
    const Picture again = render(sphere_file(), with(ragged, {"--view", "0,0", "--light", "1,0,0"}), "ragged_a2.png");
    ASSERT_EQ(a.width, kSize);
    EXPECT_EQ(count_differing(a, again, 0), 0) << "two renders of the same view differ";

    // Visibly ragged: the black region's edge strays from the clean line x = alpha by pixels.
    double worst = 0;
    const std::vector<int> edges = black_edge_per_row(a);
    for (int y = int(kCenter) - terminator_half_height(); y <= int(kCenter) + terminator_half_height(); ++y)
        if (edges[y] >= 0) worst = std::max(worst, std::abs(edges[y] - kLineX));
    std::printf("[ ragged   ] terminator strays up to %.1f px from the clean line\n", worst);
    EXPECT_GT(worst, 4.0);

    // The camera turned 40 degrees about +Y with the light kept fixed on the model (its camera-space
    // direction turned back by the same angle): each visible surface point must be black in both
    // pictures or in neither.
    const double az = 40 * kPi / 180;
    const std::string light = std::to_string(std::cos(az)) + ",0," + std::to_string(std::sin(az));
    const Picture b = render(sphere_file(), with(ragged, {"--view", "40,0", "--light", light}), "ragged_b.png");
    // The same camera move with the light fixed to the camera instead: the pattern must change.
    const Picture c = render(sphere_file(), with(ragged, {"--view", "40,0", "--light", "1,0,0"}), "ragged_c.png");
    ASSERT_EQ(b.width, kSize);
    auto mismatch_with_a = [&](const Picture& other) {
        long compared = 0, differ = 0;
        for (int py = 0; py < kSize; ++py) {
            for (int px = 0; px < kSize; ++px) {
                const double x = (px + 0.5 - kCenter) / kRadius, y = (kCenter - (py + 0.5)) / kRadius;
                if (x * x + y * y > 0.9) continue;
                const double z = std::sqrt(1 - x * x - y * y);
                // Camera at azimuth az: right = (cos az, 0, -sin az), toward = (sin az, 0, cos az).
                const double wx = x * std::cos(az) + z * std::sin(az);
                const double wz = -x * std::sin(az) + z * std::cos(az);
                if (wz < 0.3) continue;  // seen too obliquely (or not at all) from view 0,0
                const int ax = int(std::floor(kCenter + wx * kRadius)), ay = int(std::floor(kCenter - y * kRadius));
                ++compared;
                differ += is_black(a, ax, ay) != is_black(other, px, py);
            }
        }
        return compared > 0 ? double(differ) / compared : 1.0;
    };
    const double fixed = mismatch_with_a(b), camera_light = mismatch_with_a(c);
    std::printf("[ ragged   ] camera turned 40 deg: %.2f%% of surface points change shade with the light fixed to "
                "the model, %.2f%% with it fixed to the camera\n",
                100 * fixed, 100 * camera_light);
    EXPECT_LT(fixed, 0.01) << "the ragged pattern moves on the surface when the camera moves";
    EXPECT_GT(camera_light, 5 * fixed);
}

// Where GL's storage block limit is below a segment per triangle (llvmpipe: 128 MiB, reached at
// about 500,000 triangles of smooth silhouette), the segment buffer is capped and the shaders
// drop what does not fit, with a note on stderr. Shown here on a small mesh by lowering the limit
// through the test seam: a full buffer is drawn unchanged, a tiny one draws part of the lines
// and nothing is read past it.
TEST(SegmentCapacity, ACappedBufferDropsSegmentsButNeverReadsPastIt) {
    const std::vector<std::string> args = {coarse_sphere_file(), "--headless", "--size", "256x256", "--passes",
                                           "smooth-silhouette,shadow", "--view", "30,20", "--light", "1,0.3,0.5"};
    auto render_with_limit = [&](const std::string& limit, const std::string& name, RunResult& run) {
        std::vector<std::string> full = args;
        full.insert(full.end(), {"-o", scratch_dir() + name});
        run = run_program(inkview_path(), full, limit.empty() ? "" : "env INKFIN_TEST_SEGMENT_LIMIT=" + limit);
        EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
        return read_png(scratch_dir() + name);
    };
    RunResult plain_run, roomy_run, tight_run;
    const Picture plain = render_with_limit("", "capacity_plain.png", plain_run);
    const Picture roomy = render_with_limit(std::to_string(1 << 30), "capacity_roomy.png", roomy_run);
    const Picture tight = render_with_limit(std::to_string(8 * 64), "capacity_tight.png", tight_run);
    EXPECT_EQ(count_differing(plain, roomy, 0), 0);
    EXPECT_TRUE(roomy_run.stderr_text.empty()) << roomy_run.stderr_text;
    EXPECT_NE(tight_run.stderr_text.find("smooth-silhouette: 320 triangles could give 1280 segments; this GL stores at "
                                         "most 8 per frame"),
              std::string::npos)
        << tight_run.stderr_text;
    EXPECT_NE(tight_run.stderr_text.find("shadow: 320 triangles could give 320 segments"), std::string::npos)
        << tight_run.stderr_text;
    long ink_plain = 0, ink_tight = 0;
    for (int y = 0; y < plain.height; ++y)
        for (int x = 0; x < plain.width; ++x) {
            ink_plain += plain.is_ink(x, y);
            ink_tight += tight.is_ink(x, y);
        }
    EXPECT_GT(ink_tight, 0);
    EXPECT_LT(ink_tight, ink_plain / 2);
}

}  // namespace
}  // namespace inkfin_test
