// Hard edges (format 1.2's render vertices): a face whose corners all shade with its own normal
// is drawn in one tone, black exactly when n.l < alpha, as Brown's formula says for that one
// normal; the same cube with one normal per corner position (the smooth cube) is not, which is
// what these tests would catch if the runtime drew the welded vertices.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "in_process.h"
#include "render_harness.h"
#include "test_meshes.h"
#include "view_math.h"

namespace inkfin_test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAzimuth = 30, kElevation = 20, kAlpha = 0.4;

// The light from the viewer ("--light 0,0,1" in camera space): n.l of a face is n.v.
Vec3 toward_viewer() {
    const double az = kAzimuth * kPi / 180, el = kElevation * kPi / 180;
    return {std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
}

Picture draw_cube(const std::string& file, const std::string& name) {
    return draw_in_process(file, {"--size", "256x256", "--ortho", "--view", "30,20", "--light", "0,0,1", "--alpha",
                                  "0.4", "--passes", "fill"},
                           name);
}

struct FaceTones {
    int lowest = 255, highest = 0;
};

// The gray level over a 7 x 7 grid inside the face of the cube [-1, 1]^3 whose outward normal
// is `n` (an axis), keeping 0.25 from its edges.
FaceTones tones_of_face(const Picture& p, Vec3 n) {
    const ViewProjector project{{0, 0, 0}, std::sqrt(3.0), kAzimuth, kElevation, 0.9, true, 256, 256};
    const Vec3 u = std::abs(n.x) > 0.5 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
    const Vec3 w = cross(n, u);
    FaceTones tones;
    for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 7; ++j) {
            const double a = -0.75 + 0.25 * i, b = -0.75 + 0.25 * j;
            const Pixel px = project(n + a * u + b * w);
            const int level = p.at(int(px.x), int(px.y))[0];
            tones.lowest = std::min(tones.lowest, level);
            tones.highest = std::max(tones.highest, level);
        }
    return tones;
}

TEST(HardEdges, EachFlatFaceIsOneToneBlackExactlyBelowAlpha) {
    const Picture p = draw_cube(flat_cube_file(), "flat_cube.png");
    ASSERT_EQ(p.width, 256);
    const Vec3 v = toward_viewer();
    for (Vec3 n : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {  // the three faces the view sees
        const double n_dot_l = dot(n, v);
        SCOPED_TRACE("face (" + std::to_string(n.x) + ", " + std::to_string(n.y) + ", " + std::to_string(n.z) +
                     "), n.l " + std::to_string(n_dot_l));
        const FaceTones tones = tones_of_face(p, n);
        EXPECT_LE(tones.highest - tones.lowest, 1) << "a flat face in more than one tone";
        if (n_dot_l < kAlpha) {
            EXPECT_EQ(tones.highest, 0) << "below alpha: all black";
        } else {
            const double expected = 255.0 * (std::pow(n_dot_l / 2, 2) + 0.75);
            EXPECT_NEAR(tones.lowest, expected, 2.0);
        }
    }
}

// The control: the same cube with one normal per corner position shades its faces with the
// corners' diagonal normals, so a face is not one tone (and the check above would see it).
TEST(HardEdges, TheSmoothCubeIsNotOneTonePerFace) {
    const std::string file = scratch_dir() + "smooth_cube.emesh";
    write_emesh(file, make_cube());
    const Picture p = draw_cube(file, "smooth_cube.png");
    ASSERT_EQ(p.width, 256);
    int most_tones = 0;
    for (Vec3 n : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
        const FaceTones tones = tones_of_face(p, n);
        most_tones = std::max(most_tones, tones.highest - tones.lowest);
    }
    EXPECT_GT(most_tones, 20);
}

}  // namespace
}  // namespace inkfin_test
