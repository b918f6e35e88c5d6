// Lines stay on the posed surface: a sphere whose node is animated (turned a quarter round its
// own axis, then moved sideways along +X, the picture's right from view 0,0) is drawn with every
// line pass at those times, orthographic, and
// compared with the still sphere's own picture, unmoved and moved by the same number of pixels.
// A UV sphere of 32 segments turned by 90 degrees about its axis is the same sphere, so the
// picture must not change; moved by exactly 16 pixels, the picture is the still one shifted.
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "animated_gltf.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

constexpr int kSize = 256;
constexpr float kFit = 0.8f;

// The picture shifted `dx` pixels to the right (paper where it comes in).
Picture shifted(const Picture& p, int dx) {
    Picture out = p;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) {
            uint8_t* to = &out.rgba[(size_t(y) * p.width + x) * 4];
            const int from = x - dx;
            if (from < 0) {
                to[0] = to[1] = to[2] = to[3] = 255;
            } else {
                const uint8_t* src = p.at(from, y);
                for (int k = 0; k < 4; ++k) to[k] = src[k];
            }
        }
    return out;
}

TEST(AnimatedSphere, EveryLineFollowsTheMovingSurface) {
    if (!file_exists(inkbake_path())) GTEST_SKIP() << "inkbake is not built";
    // Where the lines are, not the brush: the chained strokes' texture starts where each chain's
    // does, which turning the sphere onto itself moves (stroke_chains_test.cpp tests the brush).
    const SolidBrush solid_brush;
    const TestMesh sphere = make_uv_sphere(32, 16);
    // The framing is the rest pose's: radius 1 at 0.8 of half of 256 px: 102.4 px a unit.
    const float pixels_per_unit = kFit * kSize / 2.0f;
    const float move = 16.0f / pixels_per_unit;
    const float s = std::sqrt(0.5f);
    const std::string glb = scratch_dir() + "moving_sphere.glb", animated = scratch_dir() + "moving_sphere.emesh";
    write_animated_glb(glb, sphere,
                       {{0.0f, {0, 0, 0}, {0, 0, 0, 1}}, {1.0f, {0, 0, 0}, {0, s, 0, s}}, {2.0f, {move, 0, 0}, {0, 0, 0, 1}}});
    RunResult bake = run_program(inkbake_path(), {glb, "-o", animated, "-q"});
    ASSERT_EQ(bake.exit_code, 0) << bake.stderr_text;
    const std::string still = scratch_dir() + "still_sphere.emesh";
    write_emesh(still, sphere);

    for (const char* passes : {"fill,outline", "fill,shadow", "fill,smooth-silhouette", "outline,shadow,smooth-silhouette"}) {
        SCOPED_TRACE(passes);
        auto draw = [&](const std::string& file, const char* drawn, const std::vector<std::string>& extra,
                        const std::string& name) {
            std::vector<std::string> args = {"--ortho", "--fit", "0.8", "--view", "0,0", "--passes", drawn,
                                             "--light", "-1,1,0.6"};
            args.insert(args.end(), extra.begin(), extra.end());
            return render_program_256(file, args, name);
        };
        const Picture rest = draw(still, passes, {}, "sphere_still.png");
        const Picture turned = draw(animated, passes, {"--time", "1"}, "sphere_turned.png");
        const Picture moved = draw(animated, passes, {"--time", "2"}, "sphere_moved.png");
        const long ink = count_ink(rest);
        ASSERT_GT(ink, 300) << "there is ink";
        // The same sphere, turned onto itself: the ink where the still sphere's is.
        EXPECT_LE(ink_without_partner(turned, rest, 1), ink / 100) << "of " << ink << " ink pixels";
        // Moved 16 px to the right: the still picture moved (the light is fixed to the camera, and
        // moving a sphere sideways under an orthographic camera changes nothing else).
        EXPECT_LE(ink_without_partner(moved, shifted(rest, 16), 1), ink / 100) << "of " << ink << " ink pixels";
        EXPECT_GT(ink_without_partner(moved, rest, 1), ink / 20) << "it did move";
    }
}

}  // namespace
}  // namespace inkfin_test
