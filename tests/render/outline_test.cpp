// The outline pass alone (with its depth-only pre-pass) draws exactly the visible outline.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "outline_checks.h"
#include "in_process.h"
#include "render_harness.h"
#include "test_meshes.h"
#include "view_math.h"

namespace inkfin_test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLineWidth = 3.0;

Picture render(const std::string& mesh, const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> args = {"--size", "256x256", "--line-width", "3"};
    args.insert(args.end(), extra.begin(), extra.end());
    if (std::find(extra.begin(), extra.end(), "--passes") == extra.end()) {
        args.push_back("--passes");
        args.push_back("outline");
    }
    return draw_in_process(mesh, args, name);
}

TEST(OutlineAlone, SphereOrthoIsTheCircleOnly) {
    expect_circle_outline(render(sphere_file(), {"--ortho"}, "sphere_outline_ortho.png"), 0.9 * 128);
}

// Under perspective the silhouette is the tangent cone's circle: angular radius asin(1 / d)
// with d = (1 / fit) / sin(15 degrees), the camera distance the contract's fit gives.
TEST(OutlineAlone, SpherePerspectiveIsTheTangentCircle) {
    const double half_fov = 15.0 * kPi / 180;
    const double angular = std::asin(0.9 * std::sin(half_fov));
    const double R = std::tan(angular) / std::tan(half_fov) * 128;
    expect_circle_outline(render(sphere_file(), {}, "sphere_outline_persp.png"), R);
}

// Lines are as wide in pixels near and far: the rim of the sphere at two distances (perspective)
// and at two image sizes has the same run of ink across it. The brush texture keeps the middle
// 40% of the width solid, and its edges wander, so the run is between 0.4 and 1 times the width.
TEST(OutlineAlone, WidthInPixelsWhateverTheDistanceOrSize) {
    for (const char* fit : {"0.3", "0.9"}) {
        for (const char* size : {"256x256", "512x512"}) {
            SCOPED_TRACE(std::string("fit ") + fit + ", size " + size);
            const Picture p = draw_in_process(sphere_file(), {"--size", size, "--fit", fit, "--passes", "outline",
                                                              "--line-width", "10"});
            ASSERT_GT(p.width, 0);
            long widest = 0;
            for (int y = p.height / 2 - 20; y < p.height / 2 + 20; ++y) {  // the right rim, about level
                long run_length = 0;
                for (int x = p.width / 2; x < p.width; ++x) run_length += p.is_ink(x, y);
                widest = std::max(widest, run_length);
            }
            EXPECT_GE(widest, 4);
            EXPECT_LE(widest, 10);
        }
    }
}

const double kCornerOnElevation = std::atan(1.0 / std::sqrt(2.0)) * 180 / kPi;  // 35.26 degrees

// The cube [-1, 1]^3 corner-on from (1, 1, 1), orthographic, 256 x 256: as the tests below
// project it, and as inkview draws it with `extra`.
const ViewProjector kCornerOnOrtho{{0, 0, 0}, std::sqrt(3.0), 45, kCornerOnElevation, 0.9, true, 256, 256};
Picture render_corner_on(const std::string& cube, std::vector<std::string> extra, const std::string& name) {
    extra.insert(extra.begin(), {"--ortho", "--view", "45," + std::to_string(kCornerOnElevation)});
    return render(cube, extra, name);
}

TEST(OutlineAlone, CubeCornerOnShowsTheSixSilhouetteEdgesOrtho) {
    expect_cube_silhouette(render_corner_on(cube_file(), {"--creases", "off"}, "cube_ortho.png"), kCornerOnOrtho);
}

TEST(OutlineAlone, CubeCornerOnShowsTheSixSilhouetteEdgesPerspective) {
    const ViewProjector project{{0, 0, 0}, std::sqrt(3.0), 45, kCornerOnElevation, 0.9, false, 256, 256};
    expect_cube_silhouette(render(cube_file(), {"--view", "45," + std::to_string(kCornerOnElevation), "--creases", "off"},
                                  "cube_persp.png"),
                           project);
}

// With creases on, the three edges at the near corner appear; the three at the far corner are
// creases too, but facing away, so their spokes stay empty.
TEST(OutlineAlone, CreasesShowOnlyWhereVisible) {
    const ViewProjector& project = kCornerOnOrtho;
    const Picture p = render_corner_on(cube_file(), {"--crease-angle", "45"}, "cube_creases.png");
    ASSERT_EQ(p.width, 256);
    for (Vec3 near_end : kNearEnds) EXPECT_GE(spoke_ink(p, project, near_end), 22);
    for (Vec3 far_end : kFarEnds) EXPECT_EQ(spoke_ink(p, project, far_end), 0);
}

// By default the outline draws the creases the file flags: corner-on, the hexagon and the three
// near edges, 9 edges, and nothing of the 3 hidden ones. The light comes from the viewer, so all
// three faces are lit.
TEST(OutlineAlone, BakedCreasesAreDrawnByDefault) {
    const ViewProjector& project = kCornerOnOrtho;
    const Picture p = render_corner_on(flat_cube_file(), {"--light", "0,0,1"}, "cube_baked_creases.png");
    ASSERT_EQ(p.width, 256);
    for (Vec3 near_end : kNearEnds) EXPECT_GE(spoke_ink(p, project, near_end), 22);
    for (Vec3 far_end : kFarEnds) EXPECT_EQ(spoke_ink(p, project, far_end), 0);
    // The silhouette is all there too (and --creases off leaves exactly it: the tests above).
    const Pixel a = project(kHexagon[0]), b = project(kHexagon[1]);
    int hexagon_ink = 0;
    for (int s = 5; s < 35; ++s) {
        const double t = s / 40.0;
        hexagon_ink += p.is_ink(int(a.x + t * (b.x - a.x)), int(a.y + t * (b.y - a.y))) ||
                       p.is_ink(int(a.x + t * (b.x - a.x)) + 1, int(a.y + t * (b.y - a.y)));
    }
    EXPECT_GE(hexagon_ink, 28);
}

// A 1.0 file's CREASE flags say only that an edge is sharper than the bake's angle (on a scan,
// its noise): not drawn unless asked for. The smooth cube is such a file.
TEST(OutlineAlone, AnOlderFilesCreaseFlagsAreNotDrawnByDefault) {
    const Picture p = render_corner_on(cube_file(), {"--light", "0,0,1"}, "cube_old_creases.png");
    ASSERT_EQ(p.width, 256);
    for (Vec3 near_end : kNearEnds) EXPECT_EQ(spoke_ink(p, kCornerOnOrtho, near_end), 0);
}

// A baked crease between two black faces draws nothing: the black already says where the form
// turns. With alpha 0.9 the three faces (n.l = 0.577 toward the viewer) are all black.
TEST(OutlineAlone, BakedCreaseBetweenBlackFacesDrawsNothing) {
    const Picture p = render_corner_on(flat_cube_file(), {"--light", "0,0,1", "--alpha", "0.9"}, "cube_black_creases.png");
    ASSERT_EQ(p.width, 256);
    for (Vec3 near_end : kNearEnds) EXPECT_EQ(spoke_ink(p, kCornerOnOrtho, near_end), 0);
}

// An open mesh shows both its sides, and so its creases from both: a sheet folded by 60 degrees
// along x = 0, seen from the front and from behind (where both faces look away from the camera,
// and the fold is in plain view all the same).
TEST(OutlineAlone, CreasesOfAnOpenMeshShowFromBothSides) {
    TestMesh sheet;
    const float points[6][3] = {{-1, -1, 0}, {0, -1, 0}, {0, 1, 0}, {-1, 1, 0}, {0.5f, -1, -0.8660254f}, {0.5f, 1, -0.8660254f}};
    for (const auto& p : points) sheet.vertices.push_back({{p[0], p[1], p[2]}, {0, 0, 1}});
    sheet.triangles = {{{0, 1, 2}}, {{0, 2, 3}}, {{1, 4, 5}}, {{1, 5, 2}}};
    const std::string file = scratch_dir() + "folded_sheet.emesh";
    write_emesh(file, sheet);
    // Bounds (-1, -1, -0.866) .. (0.5, 1, 0): center (-0.25, 0, -0.433).
    const Vec3 center{-0.25, 0, -0.4330127};
    double radius = 0;
    for (const auto& p : points) {
        const Vec3 d = Vec3{p[0], p[1], p[2]} - center;
        radius = std::max(radius, std::sqrt(dot(d, d)));
    }
    for (const char* view : {"0,0", "180,0"}) {
        SCOPED_TRACE(std::string("view ") + view);
        const double azimuth = std::string(view) == "0,0" ? 0 : 180;
        const ViewProjector project{center, radius, azimuth, 0, 0.9, true, 256, 256};
        const Picture p = render(file, {"--ortho", "--view", view, "--crease-angle", "30"},
                                 std::string("folded_sheet_") + (azimuth == 0 ? "front" : "back") + ".png");
        ASSERT_EQ(p.width, 256);
        const Pixel a = project({0, -1, 0}), b = project({0, 1, 0});
        int missing = 0;
        for (int s = 8; s <= 32; ++s) {  // the fold's middle, away from the boundary at its ends
            const double t = s / 40.0;
            const Pixel q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
            bool found = false;
            for (int dy = -1; dy <= 1 && !found; ++dy)
                for (int dx = -1; dx <= 1 && !found; ++dx) found = p.is_ink(int(q.x) + dx, int(q.y) + dy);
            missing += !found;
        }
        EXPECT_EQ(missing, 0) << "gaps along the fold";
    }
}

// A small cube wholly behind a big one: its front face's edges are silhouettes, and only the
// depth pre-pass (outline alone) or the fill can hide them.
void expect_hidden_cube_hidden(const std::vector<std::string>& passes, const std::string& name) {
    std::vector<std::string> args = {"--ortho", "--view", "0,0"};
    args.insert(args.end(), passes.begin(), passes.end());
    const Picture p = render(two_cubes_file(), args, name);
    ASSERT_EQ(p.width, 256);
    // Bounds z from -3.5 to 1: center (0, 0, -1.25), radius |(1, 1, 2.25)|.
    const double radius = std::sqrt(1 + 1 + 2.25 * 2.25);
    const ViewProjector project{{0, 0, -1.25}, radius, 0, 0, 0.9, true, 256, 256};
    const Pixel big_min = project({-1, 1, 1}), big_max = project({1, -1, 1});
    long hidden_ink = 0, visible_ink = 0;
    for (int y = 0; y < p.height; ++y) {
        for (int x = 0; x < p.width; ++x) {
            if (!p.is_ink(x, y)) continue;
            const bool well_inside = x > big_min.x + 4 && x < big_max.x - 4 && y > big_min.y + 4 && y < big_max.y - 4;
            (well_inside ? hidden_ink : visible_ink) += 1;
        }
    }
    EXPECT_EQ(hidden_ink, 0) << "edges of the hidden cube show through";
    EXPECT_GT(visible_ink, 4 * (big_max.x - big_min.x)) << "the big cube's outline is missing";
}

TEST(OutlineAlone, DepthPrePassHidesWhatTheModelHides) {
    expect_hidden_cube_hidden({"--passes", "outline"}, "two_cubes_outline.png");
}

TEST(OutlineWithFill, FillHidesWhatTheModelHides) {
    expect_hidden_cube_hidden({"--passes", "fill,outline", "--light", "0,0,1"}, "two_cubes_fill.png");
}

}  // namespace
}  // namespace inkfin_test
