// The hatch pass: strokes along the baked field (inkbake --field) in the shadow and the gray
// band above it; the light beyond the band untouched; the same on every run; nothing (with a
// note) for a file without the field.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render_harness.h"
#include "stroke_direction.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

// The unit sphere in a 256 x 256 orthographic view from +Z: its radius (inkbake's bounding
// radius, 1) fills 0.9 of the half side. With the light along +X, n.l at a pixel is its x.
constexpr double kSpherePx = 0.9 * 128;
const std::vector<std::string> kSideLight = {"--ortho", "--view", "0,0", "--light", "1,0,0", "--alpha", "0.35",
                                             "--hatch-band", "0.15", "--hatch-spacing", "0.08"};

// The unit icosphere (level 3) baked with a field, made once.
const std::string& sphere_with_field() {
    static const std::string path = [] {
        if (!file_exists(inkbake_path())) return std::string();
        const std::string obj = scratch_dir() + "hatch_sphere.obj", out = scratch_dir() + "hatch_sphere.emesh";
        write_obj(obj, {make_icosphere(3)});
        RunResult run = run_program(inkbake_path(), {obj, "-o", out, "-q", "--field"});
        EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
        return run.exit_code == 0 ? out : std::string();
    }();
    return path;
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

// Counts over the pixels whose sphere point (x, y) satisfies `where`.
struct Counts {
    long pixels = 0, ink = 0, differing = 0;
};
template <class Where>
Counts count_where(const Picture& p, const Picture& reference, Where where) {
    Counts c;
    for (int py = 0; py < p.height; ++py)
        for (int px = 0; px < p.width; ++px) {
            const double x = (px + 0.5 - 128) / kSpherePx, y = (128 - py - 0.5) / kSpherePx;
            if (x * x + y * y > 0.9 * 0.9 || !where(x, y)) continue;  // off the rim
            ++c.pixels;
            c.ink += p.is_ink(px, py);
            const uint8_t *a = p.at(px, py), *b = reference.at(px, py);
            c.differing += a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
        }
    return c;
}

TEST(Hatch, StrokesInTheShadowAndTheBandOnlyAndTheSameEveryRun) {
    if (sphere_with_field().empty()) GTEST_SKIP() << "inkbake is not built";
    const Picture fill = draw_256(sphere_with_field(), with(kSideLight, {"--passes", "fill"}));
    const Picture hatched = draw_256(sphere_with_field(), with(kSideLight, {"--passes", "fill,hatch"}));
    const Picture again = draw_256(sphere_with_field(), with(kSideLight, {"--passes", "fill,hatch"}));
    ASSERT_EQ(hatched.width, 256);
    EXPECT_EQ(count_differing(hatched, again, 0), 0);
    // Beyond the band (n.l - alpha > 0.15, with a margin for the mesh's facets): the fill's pixels.
    const Counts light = count_where(hatched, fill, [](double x, double) { return x > 0.6; });
    EXPECT_GT(light.pixels, 500);
    EXPECT_EQ(light.differing, 0);
    // The shadow: mostly ink, broken by paper gaps.
    const Counts shadow = count_where(hatched, fill, [](double x, double) { return x < 0.25 && x > -0.6; });
    EXPECT_GT(shadow.ink, 0.7 * shadow.pixels);
    EXPECT_LT(shadow.ink, 0.995 * shadow.pixels) << "no paper gaps in the shadow";
    // The band: some ink where the fill has none.
    const Counts band = count_where(hatched, fill, [](double x, double) { return x > 0.37 && x < 0.45; });
    const Counts band_fill = count_where(fill, fill, [](double x, double) { return x > 0.37 && x < 0.45; });
    EXPECT_EQ(band_fill.ink, 0);
    EXPECT_GT(band.ink, 0.1 * band.pixels);
}

// The stripes run along the baked field. On the tube the bake's line field follows the larger
// curvature, the circumference (checked here from FELD: at every vertex across the axis): so seen
// from the side the stripes cross the tube's image at right angles to its axis, tilted 30
// degrees; the axis direction, the other principal direction, is 90 degrees off. The direction of
// the ink in each 24-pixel patch (structure tensor) is compared with the field's projection
// there, read from the file.
TEST(Hatch, StripesFollowTheBakedField) {
    const std::string tube = bake_tube("hatch_tube", 0);
    if (tube.empty()) GTEST_SKIP() << "inkbake is not built";
    const ProjectedField field(tube);
    ASSERT_TRUE(field.ok());
    const double t = kTubeTiltDeg * 3.14159265358979323846 / 180;
    for (size_t v = 0; v < field.view().field.size; ++v) {
        const float* d = field.view().field.data[v].direction;
        ASSERT_LT(std::abs(-d[0] * std::sin(t) + d[1] * std::cos(t)), 0.05) << "vertex " << v << ": not around the tube";
    }
    // The light from the viewer and the whole front in the band, where stripes are ink on paper.
    const Picture p = draw_256(tube, {"--passes", "fill,hatch", "--ortho", "--view", "0,0", "--light", "0,0,1",
                                        "--alpha", "-0.2", "--hatch-band", "1.5", "--hatch-spacing", "0.08"});
    ASSERT_EQ(p.width, 256);
    std::vector<double> deviations;
    for (int y0 = 0; y0 + 24 <= 256; y0 += 24)
        for (int x0 = 0; x0 + 24 <= 256; x0 += 24) {
            double expected;
            if (!field.angle_at(x0 + 12, y0 + 12, expected)) continue;
            const PatchDirection drawn = stroke_direction(p, x0, y0, 24);
            if (drawn.energy < 2 || drawn.coherence < 0.5) continue;  // too little ink, or no one direction
            deviations.push_back(line_difference_deg(drawn.angle, expected));
        }
    ASSERT_GE(deviations.size(), 20u) << "patches with stripes";
    std::sort(deviations.begin(), deviations.end());
    EXPECT_LT(deviations[deviations.size() / 2], 6.0) << "median angle between the stripes and the field";
    EXPECT_LT(deviations[deviations.size() * 9 / 10], 10.0) << "90th percentile";
}

TEST(Hatch, FileWithoutFieldDrawsNothingAndSaysSo) {
    std::string note;
    const Picture hatched = draw_256(sphere_file(), {"--passes", "fill,outline,hatch"}, &note);
    const Picture plain = draw_256(sphere_file(), {"--passes", "fill,outline"});
    ASSERT_EQ(hatched.width, 256);
    EXPECT_EQ(count_differing(hatched, plain, 0), 0);
    EXPECT_NE(note.find("hatch pass draws nothing"), std::string::npos) << note;
}

}  // namespace
}  // namespace inkfin_test
