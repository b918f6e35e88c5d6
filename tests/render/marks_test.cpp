// The marks pass: ink marks at the baked seeds (inkbake --field --marks), drawn only on visible
// surface, the same on every run, fixed to the surface as the camera moves, and nothing (with a
// note, not an error) for a file baked without them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "render_harness.h"
#include "stroke_direction.h"
#include "test_meshes.h"
#include "view_math.h"  // Pixel

namespace inkfin_test {
namespace {

constexpr int kSide = 256;

// The square [-h, h]^2 at depth z, facing +Z: a flat occluder, with no curvature and one normal,
// so none of its own marks are in the terminator band of a light from the viewer.
TestMesh make_square(double h, double z) {
    TestMesh square;
    const float s = float(h), d = float(z);
    square.vertices = {{{-s, -s, d}, {0, 0, 1}}, {{s, -s, d}, {0, 0, 1}}, {{s, s, d}, {0, 0, 1}}, {{-s, s, d}, {0, 0, 1}}};
    square.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
    return square;
}

std::string bake_with_marks(const std::vector<TestMesh>& parts, const std::string& name, int marks) {
    const std::string obj = scratch_dir() + name + ".obj", out = scratch_dir() + name + ".emesh";
    write_obj(obj, parts);
    RunResult run = run_program(inkbake_path(), {obj, "-o", out, "-q", "--field", "--marks", std::to_string(marks)});
    EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
    return run.exit_code == 0 ? out : "";
}

// The unit icosphere with 2000 seeds, made once.
const std::string& marked_sphere() {
    static const std::string path = bake_with_marks({make_icosphere(3)}, "marked_sphere", 2000);
    return path;
}

long ink_pixels(const Picture& p) {
    long count = 0;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) count += p.is_ink(x, y);
    return count;
}

// The ink's 8-connected blobs with their centroid, pixel count and second moments.
struct Blob {
    double x = 0, y = 0, xx = 0, xy = 0, yy = 0;
    long pixels = 0;
};
std::vector<Blob> blobs(const Picture& p) {
    std::vector<int> seen(size_t(p.width) * p.height, 0);
    std::vector<Blob> out;
    for (int y0 = 0; y0 < p.height; ++y0)
        for (int x0 = 0; x0 < p.width; ++x0) {
            if (!p.is_ink(x0, y0) || seen[size_t(y0) * p.width + x0]) continue;
            std::vector<std::pair<int, int>> stack = {{x0, y0}}, members;
            seen[size_t(y0) * p.width + x0] = 1;
            while (!stack.empty()) {
                const auto [x, y] = stack.back();
                stack.pop_back();
                members.push_back({x, y});
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (!p.is_ink(nx, ny) || seen[size_t(ny) * p.width + nx]) continue;
                        seen[size_t(ny) * p.width + nx] = 1;
                        stack.push_back({nx, ny});
                    }
            }
            Blob b;
            b.pixels = long(members.size());
            for (const auto& [x, y] : members) b.x += x + 0.5, b.y += y + 0.5;
            b.x /= b.pixels, b.y /= b.pixels;
            for (const auto& [x, y] : members) {
                const double dx = x + 0.5 - b.x, dy = y + 0.5 - b.y;
                b.xx += dx * dx, b.xy += dx * dy, b.yy += dy * dy;
            }
            out.push_back(b);
        }
    return out;
}

// The centroids of the ink's blobs: one per mark, or a few touching marks.
std::vector<Pixel> blob_centroids(const Picture& p) {
    std::vector<Pixel> centroids;
    for (const Blob& blob : blobs(p)) centroids.push_back({blob.x, blob.y});
    return centroids;
}

// A light from the viewer: the terminator band is a ring on the sphere's front.
const std::vector<std::string> kMarksAlone = {"--passes", "marks", "--ortho", "--view", "0,0", "--light", "0,0,1",
                                              "--mark-size", "8"};

TEST(Marks, TwoRendersOfTheSameViewAreIdentical) {
    if (marked_sphere().empty()) GTEST_SKIP() << "inkbake is not built";
    const std::vector<std::string> view = {"--passes", "fill,outline,marks", "--view", "30,20"};
    const Picture a = draw_256(marked_sphere(), view);
    const Picture b = draw_256(marked_sphere(), view);
    ASSERT_EQ(a.width, kSide);
    EXPECT_EQ(count_differing(a, b, 0), 0);
    // And the marks are there: more ink than the outline alone gives.
    const Picture outline = draw_256(marked_sphere(), {"--passes", "fill,outline", "--view", "30,20"});
    EXPECT_GT(ink_pixels(a), ink_pixels(outline) + 200);
}

TEST(Marks, OnlyOnVisibleSurface) {
    if (!file_exists(inkbake_path())) GTEST_SKIP() << "inkbake is not built";
    // A square in front of the sphere's middle; a wide band puts marks on all of the sphere's
    // lit front (n.l > alpha), the square's own front (n.l - alpha = 0.65) just outside it.
    const std::string mesh = bake_with_marks({make_icosphere(3), make_square(0.5, 1.5)}, "sphere_behind_square", 2000);
    ASSERT_FALSE(mesh.empty());
    // The square's screen rectangle from its own outline (boundary edges are always drawn): the
    // first ink from the image's center outward, each way.
    const Picture outline = draw_256(mesh, {"--passes", "outline", "--ortho", "--view", "0,0", "--line-width", "2"});
    ASSERT_EQ(outline.width, kSide);
    auto first_ink = [&](int dx, int dy) {
        int x = kSide / 2, y = kSide / 2;
        while (x > 0 && y > 0 && x < kSide - 1 && y < kSide - 1 && !outline.is_ink(x, y)) x += dx, y += dy;
        return Pixel{double(x), double(y)};
    };
    const Pixel lo{first_ink(-1, 0).x + 2, first_ink(0, -1).y + 2}, hi{first_ink(1, 0).x - 2, first_ink(0, 1).y - 2};
    ASSERT_GT(hi.x - lo.x, 40);
    ASSERT_GT(hi.y - lo.y, 40);
    for (const char* passes : {"marks", "fill,marks"}) {
        std::vector<std::string> args = kMarksAlone;
        args[1] = passes;
        args.insert(args.end(), {"--mark-band", "0.6"});
        const Picture p = draw_256(mesh, args);
        ASSERT_EQ(p.width, kSide);
        long hidden = 0, visible = 0;
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x) {
                if (!p.is_ink(x, y)) continue;
                const bool behind_square = x >= lo.x && x <= hi.x && y >= lo.y && y <= hi.y;
                (behind_square ? hidden : visible) += 1;
            }
        EXPECT_EQ(hidden, 0) << passes << ": marks of the sphere show through the square";
        EXPECT_GT(visible, 300) << passes << ": the marks around the square are missing";
    }
}

// Marks stay on their surface points: after a small turn of the camera, nearly every mark's
// blob has one within a few pixels of where the surface point moved on screen.
TEST(Marks, StayOnTheSurfaceAsTheCameraMoves) {
    if (marked_sphere().empty()) GTEST_SKIP() << "inkbake is not built";
    std::vector<std::string> a_args = kMarksAlone, b_args = kMarksAlone;
    b_args[4] = "1.5,0";
    const Picture a = draw_256(marked_sphere(), a_args);
    const Picture b = draw_256(marked_sphere(), b_args);
    const std::vector<Pixel> before = blob_centroids(a), after = blob_centroids(b);
    ASSERT_GT(before.size(), 40u);
    size_t followed = 0;
    for (const Pixel& c : before) {
        double nearest = 1e9;
        for (const Pixel& d : after) nearest = std::min(nearest, std::hypot(d.x - c.x, d.y - c.y));
        // The sphere is 0.9 * 128 / sqrt(3) ~ 66 pixels in radius (its bounding box's sphere is
        // fitted): a 1.5 degree turn moves a surface point by at most 66 * 0.026 ~ 1.7 pixels.
        followed += nearest < 3.0;
    }
    EXPECT_GE(double(followed), 0.85 * before.size()) << followed << " of " << before.size();
}

// The density limit is on screen: the sphere at half the size keeps fewer marks, so that the
// share of its disk covered in ink stays about the same.
TEST(Marks, ScreenDensityIsTheSameAtAnyZoom) {
    if (marked_sphere().empty()) GTEST_SKIP() << "inkbake is not built";
    std::vector<std::string> near_args = kMarksAlone, far_args = kMarksAlone;
    near_args.insert(near_args.end(), {"--mark-band", "0.6"});
    far_args.insert(far_args.end(), {"--mark-band", "0.6", "--fit", "0.45"});
    const Picture near = draw_256(marked_sphere(), near_args);
    const Picture far = draw_256(marked_sphere(), far_args);
    // Disk areas: radius 0.9 and 0.45 of the half side (inkbake's radius of the unit sphere is 1).
    const double near_share = ink_pixels(near) / (3.14159265 * 115.2 * 115.2);
    const double far_share = ink_pixels(far) / (3.14159265 * 57.6 * 57.6);
    EXPECT_GT(near_share, 0.01);
    EXPECT_GT(far_share, 0.6 * near_share);
    EXPECT_LT(far_share, 1.6 * near_share);
}

// Marks lie along the baked field. On the tube seen from the side the field (the circumference,
// as the hatch test checks) crosses the tube's image at right angles to its axis; each mark's
// long axis (its blob's second moments) is compared with the field's projection at the mark,
// read from the file. The pen shapes are a stroke and an arc along the field and a tick about 30
// degrees off it (mirrored for half the marks); the strokes and arcs are the clearly elongated
// blobs, and lie within a few degrees (1.6 degrees median when written).
TEST(Marks, MarksFollowTheBakedField) {
    const std::string tube = bake_tube("marks_tube", 1500);
    if (tube.empty()) GTEST_SKIP() << "inkbake is not built";
    const ProjectedField field(tube);
    ASSERT_TRUE(field.ok());
    const Picture p = draw_256(tube, {"--passes", "marks", "--ortho", "--view", "0,0", "--light", "0,0,1",
                                        "--mark-size", "14", "--mark-band", "1", "--mark-curvature", "0.5"});
    ASSERT_EQ(p.width, kSide);
    std::vector<double> deviations;
    for (const Blob& b : blobs(p)) {
        if (b.pixels < 12 || b.pixels > 200) continue;  // a speck, or marks that touch
        const double trace = b.xx + b.yy, gap = std::sqrt((b.xx - b.yy) * (b.xx - b.yy) + 4 * b.xy * b.xy);
        if (trace - gap <= 0 || (trace + gap) / (trace - gap) < 4) continue;  // not elongated: no direction
        double expected;
        if (!field.angle_at(b.x, b.y, expected)) continue;
        const double major = 0.5 * std::atan2(2 * b.xy, b.xx - b.yy);
        deviations.push_back(line_difference_deg(line_angle_deg(std::cos(major), std::sin(major)), expected));
    }
    ASSERT_GE(deviations.size(), 15u) << "elongated marks on the tube's front";
    std::sort(deviations.begin(), deviations.end());
    EXPECT_LT(deviations[deviations.size() / 2], 5.0) << "median angle between the marks and the field";
    EXPECT_LT(deviations[deviations.size() * 7 / 10], 10.0) << "70th percentile";
}

TEST(Marks, FileWithoutSeedsDrawsNothingAndSaysSo) {
    std::string note;
    const Picture with_marks = draw_256(sphere_file(), {"--passes", "fill,outline,marks"}, &note);
    const Picture fill = draw_256(sphere_file(), {"--passes", "fill,outline"});
    ASSERT_EQ(with_marks.width, kSide);
    EXPECT_EQ(count_differing(with_marks, fill, 0), 0);
    EXPECT_NE(note.find("marks pass draws nothing"), std::string::npos) << note;
    EXPECT_EQ(note.find("marks pass draws nothing"), note.rfind("marks pass draws nothing")) << "said more than once";
}

}  // namespace
}  // namespace inkfin_test
