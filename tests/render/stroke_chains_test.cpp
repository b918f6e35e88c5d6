// Issue 15's chained strokes on shapes whose answers geometry gives: the smooth silhouette of a
// sphere is one closed stroke as long as the circle; a torus from above gives two closed
// strokes (its outer and inner circles), an open tube from the side two open ones; s grows by
// the pixel length along every stroke; a stroke behind an occluder is hidden exactly there and
// keeps its s through it; the CPU's share does not grow with the mesh.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "baked_meshes.h"
#include "in_process.h"
#include "render_harness.h"
#include "stroke_dump.h"
#include "stroke_metrics.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSize = 256;
constexpr double kCenter = kSize / 2.0;
constexpr double kDiskRadius = 0.9 * kSize / 2;  // the framing contract: the bounding sphere's disk

using inkfin::DrawnStroke;

const std::vector<std::string> kLook = {"--size", "256x256", "--ortho", "--passes", "fill,smooth-silhouette"};

std::vector<std::string> with_view(std::vector<std::string> look, const std::string& view) {
    look.push_back("--view");
    look.push_back(view);
    return look;
}

std::string file_of(const std::string& name, const TestMesh& mesh) {
    const std::string path = scratch_dir() + name;
    write_emesh(path, mesh);
    return path;
}

double distance(const DrawnStroke::Point& a, const DrawnStroke::Point& b) {
    return std::hypot(double(a.x) - b.x, double(a.y) - b.y);
}

// The stroke's pixel length, round the loop when it is closed.
double length_of(const DrawnStroke& stroke) {
    double sum = 0.0;
    const size_t n = stroke.points.size();
    for (size_t i = 0; i + 1 < n; ++i) sum += distance(stroke.points[i], stroke.points[i + 1]);
    if (stroke.closed && n > 1) sum += distance(stroke.points[n - 1], stroke.points[0]);
    return sum;
}

// Mean distance of the points from (cx, cy).
double mean_radius(const DrawnStroke& stroke, double cx, double cy) {
    double sum = 0.0;
    for (const DrawnStroke::Point& p : stroke.points) sum += std::hypot(p.x - cx, p.y - cy);
    return sum / double(stroke.points.size());
}

// Along the stroke, s changes by the pixel length between neighbours (in one direction
// throughout); a closed stroke's s may wrap once, by its length.
void expect_s_is_arc_length(const DrawnStroke& stroke, const char* what) {
    const size_t n = stroke.points.size();
    ASSERT_GE(n, 2u) << what;
    const double direction = stroke.points[1].s >= stroke.points[0].s ? 1.0 : -1.0;
    int wraps = 0;
    for (size_t i = 0; i + 1 < n; ++i) {
        const double ds = direction * (double(stroke.points[i + 1].s) - stroke.points[i].s);
        const double d = distance(stroke.points[i], stroke.points[i + 1]);
        if (stroke.closed && ds < -0.5 * length_of(stroke)) {
            ++wraps;
            continue;
        }
        EXPECT_NEAR(ds, d, 0.02 + 1e-4 * std::abs(double(stroke.points[i].s))) << what << " at point " << i;
    }
    EXPECT_LE(wraps, 1) << what;
}

// The frames' strokes as the dump holds them, for the metrics (stroke_metrics.h).
std::vector<StrokeDump> dumps_of(const std::vector<FrameStrokes>& frames) {
    std::vector<StrokeDump> dumps;
    for (const FrameStrokes& frame : frames) {
        StrokeDump dump;
        auto add = [&](const char* pass, const std::vector<DrawnStroke>& strokes) {
            for (const DrawnStroke& drawn : strokes) {
                Stroke stroke;
                stroke.pass = pass;
                stroke.closed = drawn.closed;
                for (const DrawnStroke::Point& p : drawn.points) stroke.points.push_back({p.x, p.y, p.s, p.seen});
                dump.strokes.push_back(std::move(stroke));
            }
        };
        add("outline", frame.outline);
        add("shadow", frame.shadow);
        add("silhouette", frame.silhouette);
        dumps.push_back(std::move(dump));
    }
    return dumps;
}

TEST(StrokeChains, ASpheresSilhouetteIsOneClosedStrokeAsLongAsItsCircle) {
    const std::string sphere = file_of("chain_sphere.emesh", make_uv_sphere(128, 64));
    const auto frames = draw_frames_in_process(sphere, with_view(kLook, "0,0"), {0.0f});
    ASSERT_EQ(frames.size(), 1u);
    const auto& strokes = frames[0].silhouette;
    ASSERT_EQ(strokes.size(), 1u);
    const DrawnStroke& circle = strokes[0];
    EXPECT_TRUE(circle.closed);
    const double circumference = 2.0 * kPi * kDiskRadius;
    EXPECT_NEAR(length_of(circle), circumference, 0.01 * circumference);
    EXPECT_NEAR(mean_radius(circle, kCenter, kCenter), kDiskRadius, 1.0);
    for (const DrawnStroke::Point& p : circle.points) EXPECT_TRUE(p.seen) << p.x << "," << p.y;
    expect_s_is_arc_length(circle, "the sphere's silhouette");
}

TEST(StrokeChains, ATorusFromAboveGivesTwoClosedStrokesItsTwoCircles) {
    constexpr double kMajor = 1.0, kMinor = 0.35;
    const std::string torus = file_of("chain_torus.emesh", make_torus(192, 48, kMajor, kMinor));
    const auto frames = draw_frames_in_process(torus, with_view(kLook, "0,90"), {0.0f});
    ASSERT_EQ(frames.size(), 1u);
    auto strokes = frames[0].silhouette;
    ASSERT_EQ(strokes.size(), 2u);
    std::sort(strokes.begin(), strokes.end(),
              [](const DrawnStroke& a, const DrawnStroke& b) { return length_of(a) > length_of(b); });
    const double outer = mean_radius(strokes[0], kCenter, kCenter), inner = mean_radius(strokes[1], kCenter, kCenter);
    for (const DrawnStroke& stroke : strokes) {
        EXPECT_TRUE(stroke.closed);
        const double r = mean_radius(stroke, kCenter, kCenter);
        EXPECT_NEAR(length_of(stroke), 2.0 * kPi * r, 0.01 * 2.0 * kPi * r);  // a circle about the centre
        for (const DrawnStroke::Point& p : stroke.points) EXPECT_NEAR(std::hypot(p.x - kCenter, p.y - kCenter), r, 1.5);
        expect_s_is_arc_length(stroke, "a torus circle");
    }
    EXPECT_NEAR(outer / inner, (kMajor + kMinor) / (kMajor - kMinor), 0.02 * (kMajor + kMinor) / (kMajor - kMinor));
}

TEST(StrokeChains, AnOpenTubeFromTheSideGivesTwoOpenStrokes) {
    constexpr double kHalfLength = 1.5;  // radius 1
    const std::string tube = file_of("chain_tube.emesh", make_tilted_tube(96, 12, kHalfLength, 0.0));
    const auto frames = draw_frames_in_process(tube, with_view(kLook, "0,0"), {0.0f});
    ASSERT_EQ(frames.size(), 1u);
    const auto& strokes = frames[0].silhouette;
    ASSERT_EQ(strokes.size(), 2u);
    const double left_x = std::min(strokes[0].points[0].x, strokes[1].points[0].x);
    const double right_x = std::max(strokes[0].points[0].x, strokes[1].points[0].x);
    const double separation = right_x - left_x;  // the tube's diameter, 2, on the screen
    for (const DrawnStroke& stroke : strokes) {
        EXPECT_FALSE(stroke.closed);
        const double x = stroke.points[0].x;
        for (const DrawnStroke::Point& p : stroke.points) EXPECT_NEAR(p.x, x, 0.75);  // a vertical line
        EXPECT_NEAR(length_of(stroke) / separation, kHalfLength, 0.02 * kHalfLength);  // 3 long over 2 wide
        expect_s_is_arc_length(stroke, "a tube's side");
    }
    EXPECT_NEAR(0.5 * (left_x + right_x), kCenter, 1.0);
}

// A sphere with a bar in front of it (seen from +Z): the silhouette passes behind the bar twice.
TestMesh sphere_behind_a_bar(double bar_half_width) {
    TestMesh mesh = make_uv_sphere(128, 64);
    TestMesh bar = make_flat_cube();
    const uint32_t base = uint32_t(mesh.vertices.size());
    for (emesh::Vertex v : bar.vertices) {
        v.position[0] *= float(bar_half_width);
        v.position[1] *= 1.5f;
        v.position[2] = v.position[2] * 0.1f + 1.5f;
        mesh.vertices.push_back(v);
    }
    for (emesh::Triangle t : bar.triangles) {
        for (uint32_t& i : t.v) i += base;
        mesh.triangles.push_back(t);
    }
    mesh.corner_normals.assign(make_uv_sphere(128, 64).triangles.size(), {});
    for (const auto& corners : bar.corner_normals) mesh.corner_normals.push_back(corners);
    // The sphere's corners shade with its vertex normals (the positions).
    for (size_t t = 0; t < mesh.triangles.size() - bar.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const float* p = mesh.vertices[mesh.triangles[t].v[k]].position;
            mesh.corner_normals[t][size_t(k)] = {p[0], p[1], p[2]};
        }
    return mesh;
}

TEST(StrokeChains, AStrokeBehindAnOccluderIsHiddenExactlyThereAndKeepsItsS) {
    constexpr double kBar = 0.2;  // the bar's half width, model units
    const std::string scene = file_of("chain_behind_bar.emesh", sphere_behind_a_bar(kBar));
    const auto frames = draw_frames_in_process(scene, with_view(kLook, "0,0"), {0.0f});
    ASSERT_EQ(frames.size(), 1u);
    // The sphere's stroke: the longest (the bar's own silhouette is short and straight).
    const auto& strokes = frames[0].silhouette;
    ASSERT_FALSE(strokes.empty());
    const DrawnStroke& circle = *std::max_element(strokes.begin(), strokes.end(), [](const auto& a, const auto& b) {
        return length_of(a) < length_of(b);
    });
    EXPECT_TRUE(circle.closed);
    // Scale from the stroke itself: the sphere's radius (1) in pixels.
    const double radius_px = mean_radius(circle, kCenter, kCenter);
    const double bar_px = kBar * radius_px;
    int hidden = 0;
    for (const DrawnStroke::Point& p : circle.points) {
        const double off = std::abs(p.x - kCenter);
        if (off < bar_px - 2.0) {
            EXPECT_FALSE(p.seen) << "behind the bar at " << p.x << "," << p.y;
            hidden += !p.seen;
        } else if (off > bar_px + 2.0) {
            EXPECT_TRUE(p.seen) << "beside the bar at " << p.x << "," << p.y;
        }
    }
    EXPECT_GT(hidden, 4);
    // One stroke through both hidden runs, its s never restarting there.
    expect_s_is_arc_length(circle, "the sphere behind the bar");
}

// --dump-strokes: the program's file holds the strokes the library draws for the same look, in
// the format; a name it must not write is refused before anything is drawn.
TEST(StrokeChains, TheDumpIsTheStrokesAsDrawnAndBadNamesAreRefused) {
    const std::string sphere = file_of("dump_sphere.emesh", make_uv_sphere(64, 32));
    const std::vector<std::string> look = {"--size", "256x256", "--ortho", "--view", "0,0", "--passes",
                                           "fill,outline,smooth-silhouette"};
    const std::string dump = scratch_dir() + "sphere_strokes.jsonl", png = scratch_dir() + "sphere_strokes.png";
    std::vector<std::string> args = {sphere, "--headless", "-o", png, "--dump-strokes", dump};
    args.insert(args.end(), look.begin(), look.end());
    const RunResult run = run_inkview(args);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    const StrokeDump file = read_stroke_dump(dump);
    const auto frames = draw_frames_in_process(sphere, look, {0.0f});
    ASSERT_EQ(frames.size(), 1u);
    const StrokeDump drawn = dumps_of(frames)[0];
    ASSERT_EQ(file.strokes.size(), drawn.strokes.size());
    size_t outlines = 0, silhouettes = 0;
    for (size_t i = 0; i < file.strokes.size(); ++i) {
        EXPECT_EQ(file.strokes[i].pass, drawn.strokes[i].pass);
        EXPECT_EQ(file.strokes[i].closed, drawn.strokes[i].closed);
        ASSERT_EQ(file.strokes[i].points.size(), drawn.strokes[i].points.size());
        for (size_t k = 0; k < file.strokes[i].points.size(); ++k) {
            EXPECT_NEAR(file.strokes[i].points[k].x, drawn.strokes[i].points[k].x, 1e-3);
            EXPECT_NEAR(file.strokes[i].points[k].y, drawn.strokes[i].points[k].y, 1e-3);
            EXPECT_NEAR(file.strokes[i].points[k].s, drawn.strokes[i].points[k].s, 1e-3);
            EXPECT_EQ(file.strokes[i].points[k].visible, drawn.strokes[i].points[k].visible);
        }
        outlines += file.strokes[i].pass == "outline";
        silhouettes += file.strokes[i].pass == "silhouette";
    }
    EXPECT_EQ(silhouettes, 1u);
    EXPECT_GE(outlines, 1u);

    // Refused by name, nothing written, an existing file kept.
    const std::string kept = scratch_dir() + "kept.txt";
    write_file(kept, "keep me");
    const RunResult txt = run_inkview({sphere, "--headless", "-o", png, "--dump-strokes", kept});
    EXPECT_EQ(txt.exit_code, 1);
    EXPECT_NE(txt.stderr_text.find(kept), std::string::npos) << txt.stderr_text;
    EXPECT_EQ(read_file(kept), "keep me");
    const RunResult input = run_inkview({sphere, "--headless", "-o", png, "--dump-strokes", sphere});
    EXPECT_NE(input.exit_code, 0);
    const RunResult segments = run_inkview({sphere, "--headless", "-o", png, "--dump-strokes", dump, "--strokes", "segments"});
    EXPECT_EQ(segments.exit_code, 1);
    EXPECT_NE(segments.stderr_text.find("--strokes segments"), std::string::npos) << segments.stderr_text;
}

// The chain buffers start small and grow to what a frame finds: started at 16 segments, the
// first frame's strokes are the same as with room from the start.
TEST(StrokeChains, BuffersGrowToWhatTheFrameFinds) {
    const std::string sphere = file_of("grow_sphere.emesh", make_uv_sphere(128, 64));
    const std::vector<std::string> look = {"--size", "256x256", "--view", "20,30", "--passes", "fill,outline,shadow,smooth-silhouette"};
    const auto roomy = draw_frames_in_process(sphere, look, {20.0f});
    setenv("INKFIN_TEST_CHAIN_SEGMENTS", "16", 1);
    const auto grown = draw_frames_in_process(sphere, look, {20.0f});
    unsetenv("INKFIN_TEST_CHAIN_SEGMENTS");
    ASSERT_EQ(roomy.size(), 1u);
    ASSERT_EQ(grown.size(), 1u);
    EXPECT_EQ(count_differing(roomy[0].picture, grown[0].picture, 0), 0);
    const StrokeDump a = dumps_of(roomy)[0], b = dumps_of(grown)[0];
    ASSERT_EQ(a.strokes.size(), b.strokes.size());
    size_t points = 0;
    for (size_t i = 0; i < a.strokes.size(); ++i) points += a.strokes[i].points.size();
    EXPECT_GT(points, 100u) << "more segments than the 16 the buffers started with";
}

TEST(StrokeChains, TheChainStagesGlCallsDoNotGrowWithTheMesh) {
    const std::string small = file_of("chain_small.emesh", make_icosphere(2));
    const std::string large = file_of("chain_large.emesh", make_uv_sphere(512, 256));
    const std::vector<std::string> look = {"--size", "256x256", "--passes", "fill,shadow,smooth-silhouette"};
    const auto a = draw_frames_in_process(small, look, {0.0f, 10.0f});
    const auto b = draw_frames_in_process(large, look, {0.0f, 10.0f});
    ASSERT_EQ(a.size(), 2u);
    ASSERT_EQ(b.size(), 2u);
    EXPECT_GT(a[1].chain_gl_calls, 0);
    EXPECT_EQ(a[1].chain_gl_calls, b[1].chain_gl_calls);
    EXPECT_EQ(a[0].chain_gl_calls, a[1].chain_gl_calls);
    EXPECT_FALSE(b[1].silhouette.empty());
}

std::vector<float> degrees(float from, int count) {
    std::vector<float> azimuths;
    for (int i = 0; i < count; ++i) azimuths.push_back(from + float(i));
    return azimuths;
}

const std::vector<std::string> kEveryLine = {"--size", "256x256", "--view", "0,25", "--passes",
                                             "fill,outline,shadow,smooth-silhouette"};

// The figures on a turntable of 1-degree steps, asserted: the texture slides by at most
// half a pixel (median) and 2 px (90th percentile) a frame, and the strokes live through it.
void expect_steady(const std::string& mesh, const char* what, double p90_limit, bool lifetimes) {
    constexpr int kFrames = 36;
    const auto frames = draw_frames_in_process(mesh, kEveryLine, degrees(0.0f, kFrames));
    ASSERT_EQ(frames.size(), size_t(kFrames));
    const std::vector<StrokeDump> dumps = dumps_of(frames);
    const SlideStats slide = texture_slide(dumps);
    const LifetimeStats life = stroke_lifetimes(dumps);
    std::printf("[ strokes  ] %s turntable, %d frames of 1 degree: slide median %.3f px, p90 %.3f px (%ld matched, "
                "%ld unmatched); lifetime median (outline, shadow, silhouette) %.1f, %.1f, %.1f frames\n",
                what, kFrames, slide.median(), slide.p90(), slide.matched(), slide.unmatched,
                stroke_lifetimes(dumps, "outline").median(), stroke_lifetimes(dumps, "shadow").median(),
                stroke_lifetimes(dumps, "silhouette").median());
    ASSERT_GT(slide.matched(), 1000) << what;
    EXPECT_LE(slide.median(), 0.5) << what;
    EXPECT_LE(slide.p90(), p90_limit) << what;
    if (lifetimes) {
        EXPECT_GE(life.median(), 30.0) << what;
    }
    for (const StrokeDump& dump : dumps) EXPECT_EQ(count_short_pieces(dump), 0) << what << ": a chain under 10 px";
}

TEST(StrokeCoherence, ASphereAndATorusTurntableKeepTheirBrush) {
    expect_steady(file_of("steady_sphere.emesh", make_uv_sphere(128, 64)), "sphere", 2.0, true);
    expect_steady(file_of("steady_torus.emesh", make_torus(192, 48, 1.0, 0.35)), "torus", 2.0, true);
}

// Spot's texture slide is asserted; its lifetimes are reported, not asserted: its outline and
// silhouette strokes lie close to one another in places (creases beside the silhouette, loops
// of the smooth silhouette near cusps), and the lifetime's match by overlap then follows the
// larger stroke and ends the other (README, "Measuring stroke coherence").
TEST(StrokeCoherence, SpotsTurntableKeepsItsBrush) {
    expect_steady(baked_spot(), "spot", 2.0, false);
}

TEST(StrokeCoherence, TwoFramesAtTheSameCameraAreIdentical) {
    const auto frames = draw_frames_in_process(baked_spot(), kEveryLine, {30.0f, 30.0f, 30.0f});
    ASSERT_EQ(frames.size(), 3u);
    for (size_t i = 1; i < frames.size(); ++i) {
        EXPECT_EQ(count_differing(frames[0].picture, frames[i].picture, 0), 0) << "frame " << i;
        const StrokeDump a = dumps_of({frames[0]})[0], b = dumps_of({frames[i]})[0];
        if (const char* dir = std::getenv("INKFIN_DEBUG_DUMPS")) {
            std::ofstream(std::string(dir) + "/still0.jsonl") << format_stroke_dump(a);
            std::ofstream(std::string(dir) + "/still" + std::to_string(i) + ".jsonl") << format_stroke_dump(b);
        }
        ASSERT_EQ(a.strokes.size(), b.strokes.size());
        const SlideStats slide = texture_slide(a, b);
        EXPECT_GT(slide.matched(), 100);
        EXPECT_EQ(*std::max_element(slide.slides.begin(), slide.slides.end()), 0.0) << "frame " << i;
    }
}

// A flat hexagon facing the camera: its outline is its boundary, one closed stroke with six
// corners turning 60 degrees, at places geometry gives (the unit circle's, on the framing's disk).
TestMesh flat_hexagon() {
    TestMesh mesh;
    mesh.vertices.push_back({{0, 0, 0}, {0, 0, 1}});
    for (int k = 0; k < 6; ++k) {
        const double a = kPi / 3 * k;
        mesh.vertices.push_back({{float(std::cos(a)), float(std::sin(a)), 0.0f}, {0, 0, 1}});
    }
    for (uint32_t k = 0; k < 6; ++k) mesh.triangles.push_back({{0, 1 + k, 1 + (k + 1) % 6}});
    return mesh;
}

double distance_to_segment(double x, double y, double ax, double ay, double bx, double by) {
    const double dx = bx - ax, dy = by - ay;
    const double t = std::clamp(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    return std::hypot(x - ax - t * dx, y - ay - t * dy);
}

TEST(StrokeJoins, AHexagonsCornersAreMitredWithNoNotchAndNoSpill) {
    const SolidBrush solid_brush;  // where the ink is, not the brush's texture
    constexpr double kHalfWidth = 6.0;  // a 12 px brush
    const std::string hexagon = file_of("chain_hexagon.emesh", flat_hexagon());
    const auto frames = draw_frames_in_process(
        hexagon, {"--size", "256x256", "--ortho", "--view", "0,0", "--passes", "outline", "--line-width", "12"}, {0.0f});
    ASSERT_EQ(frames.size(), 1u);
    ASSERT_EQ(frames[0].outline.size(), 1u);
    EXPECT_TRUE(frames[0].outline[0].closed);
    const Picture& p = frames[0].picture;
    double corner_x[6], corner_y[6];
    for (int k = 0; k < 6; ++k) {
        corner_x[k] = kCenter + kDiskRadius * std::cos(kPi / 3 * k);
        corner_y[k] = kCenter - kDiskRadius * std::sin(kPi / 3 * k);
    }
    long notches = 0, spills = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            double nearest = 1e30;
            for (int k = 0; k < 6; ++k)
                nearest = std::min(nearest, distance_to_segment(x + 0.5, y + 0.5, corner_x[k], corner_y[k],
                                                                corner_x[(k + 1) % 6], corner_y[(k + 1) % 6]));
            const bool ink = p.is_ink(x, y);
            if (nearest <= kHalfWidth - 1.0 && !ink) ++notches;
            // Beyond the band only a mitre's tip may ink: within half a width / cos(30) of a corner.
            if (nearest > kHalfWidth + 1.0 && ink) {
                bool in_mitre = false;
                for (int k = 0; k < 6; ++k)
                    in_mitre = in_mitre || std::hypot(x + 0.5 - corner_x[k], y + 0.5 - corner_y[k]) <=
                                               kHalfWidth / std::cos(kPi / 6) + 1.0;
                spills += !in_mitre;
            }
        }
    EXPECT_EQ(notches, 0) << "uncovered pixels inside the stroke's band";
    // Each pixel inked once: with every stroke fragment taking a quarter off the white paper, a
    // pixel two nodes both drew (an overlap at a joint) would be at 127, not 191.
    setenv("INKFIN_TEST_COUNT_INK", "1", 1);
    const auto counted = draw_frames_in_process(
        hexagon, {"--size", "256x256", "--ortho", "--view", "0,0", "--passes", "outline", "--line-width", "12"}, {0.0f});
    unsetenv("INKFIN_TEST_COUNT_INK");
    ASSERT_EQ(counted.size(), 1u);
    long once = 0, twice = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const uint8_t level = counted[0].picture.at(x, y)[0];
            once += level == 191;
            twice += level < 191;
        }
    EXPECT_GT(once, 4000) << "the stroke, inked once";
    EXPECT_EQ(twice, 0) << "pixels inked by two nodes";
    EXPECT_EQ(spills, 0) << "ink outside the band and the corners' mitres";
    // Each corner is mitred: ink on the outward bisector past where a round join would end.
    for (int k = 0; k < 6; ++k) {
        const double out_x = std::cos(kPi / 3 * k), out_y = -std::sin(kPi / 3 * k);
        const double x = corner_x[k] + (kHalfWidth + 0.3) * out_x, y = corner_y[k] + (kHalfWidth + 0.3) * out_y;
        bool beyond_round = false;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int px = int(x) + dx, py = int(y) + dy;
                beyond_round = beyond_round || (p.is_ink(px, py) && std::hypot(px + 0.5 - corner_x[k], py + 0.5 - corner_y[k]) > kHalfWidth + 0.05);
            }
        EXPECT_TRUE(beyond_round) << "corner " << k;
    }
}

}  // namespace
}  // namespace inkfin_test
