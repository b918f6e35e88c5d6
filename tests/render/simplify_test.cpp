// Shape simplification (issue 13): inkbake --simplify bakes smoothed normals, inkview --simplify S
// blends the shading toward them. On a sphere with scan-like bumps the default S leaves far fewer
// black specks and keeps the big shadow shape of the same sphere without bumps; S = 0 is the
// paper's shading to the pixel; hard surfaces do not change; a file without SNRM says so.
// Figures from tests/render/picture_shapes.h, counted on the pictures.
#include <cstdio>

#include <gtest/gtest.h>

#include "baked_meshes.h"
#include "in_process.h"
#include "picture_shapes.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {

namespace {

std::string bake_obj(const std::string& obj, const std::string& name, const std::vector<std::string>& options) {
    const std::string out = scratch_dir() + name;
    std::vector<std::string> args = {obj, "-o", out, "-q"};
    args.insert(args.end(), options.begin(), options.end());
    const RunResult run = run_program(inkbake_path(), args);
    if (run.exit_code != 0) {
        ADD_FAILURE() << "inkbake " << obj << ": " << run.stderr_text;
        return "";
    }
    return out;
}

struct ScanSpheres {
    std::string simplified;  // the bumpy sphere, baked with --simplify
    std::string plain;       // the same, baked without
    std::string clean;       // the sphere without bumps, baked without
};

const ScanSpheres& scan_spheres() {
    static const ScanSpheres files = [] {
        ScanSpheres f;
        const std::string noisy = scratch_dir() + "scan_sphere.obj", clean = scratch_dir() + "scan_sphere_clean.obj";
        write_obj(noisy, {make_scan_sphere(true)});
        write_obj(clean, {make_scan_sphere(false)});
        f.simplified = bake_obj(noisy, "scan_sphere_simplified.emesh", {"--simplify"});
        f.plain = bake_obj(noisy, "scan_sphere.emesh", {});
        f.clean = bake_obj(clean, "scan_sphere_clean.emesh", {});
        return f;
    }();
    return files;
}

const Rgb kPaper{255, 0, 0};

Picture draw_512(const std::string& mesh, const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> look = {"--size", "512x512", "--background", "ff0000"};
    look.insert(look.end(), extra.begin(), extra.end());
    return draw_in_process(mesh, look, name);
}

}  // namespace

const std::string& baked_scan_sphere() { return scan_spheres().simplified; }

namespace {

TEST(Simplify, TheBumpySphereLosesItsSpecksAndKeepsItsShadowShape) {
    const ScanSpheres& f = scan_spheres();
    ASSERT_FALSE(f.simplified.empty());
    const Picture exact = draw_512(f.simplified, {"--passes", "fill", "--simplify", "0"}, "simplify_fill_0.png");
    const Picture simple = draw_512(f.simplified, {"--passes", "fill"}, "simplify_fill_default.png");
    const Picture clean = draw_512(f.clean, {"--passes", "fill"}, "simplify_fill_clean.png");
    const IslandCount islands_exact = count_black_islands(exact, kPaper);
    const IslandCount islands_simple = count_black_islands(simple, kPaper);
    const double iou = intersection_over_union(large_black_shapes(simple, kPaper), large_black_shapes(clean, kPaper));
    const double iou_exact = intersection_over_union(large_black_shapes(exact, kPaper), large_black_shapes(clean, kPaper));

    // The paper's exact outline: no simplification, each fin on its own (no chained strokes, so
    // no --min-stroke); against it the default drawing, simplified and chained.
    const Picture lines_exact =
        draw_512(f.simplified, {"--passes", "outline", "--simplify", "0", "--strokes", "segments"}, "simplify_lines_0.png");
    const Picture lines_simple = draw_512(f.simplified, {"--passes", "outline"}, "simplify_lines_default.png");
    const PieceCount pieces_exact = count_ink_pieces(lines_exact);
    const PieceCount pieces_simple = count_ink_pieces(lines_simple);
    std::printf("[ simplify ] bumpy sphere 512 px: small islands %ld -> %ld, short outline pieces %ld -> %ld, "
                "large shapes' IoU with the smooth sphere %.3f -> %.3f\n",
                islands_exact.small, islands_simple.small, pieces_exact.short_pieces, pieces_simple.short_pieces,
                iou_exact, iou);

    EXPECT_GE(islands_exact.small, 10) << "the bumps should break the exact shading's black";
    EXPECT_LE(islands_simple.small * 5, islands_exact.small) << "at least 80% fewer small islands";
    EXPECT_GE(iou, 0.9) << "the big shadow shape should stay the smooth sphere's";
    EXPECT_GT(iou, iou_exact) << "and come closer to it than the exact shading's";
    // The bumps' rims inside the picture go (the simplification), and the short pieces that hug
    // the outer outline go with the chained strokes' --min-stroke.
    EXPECT_GE(pieces_exact.short_pieces, 10);
    EXPECT_LE(pieces_simple.short_pieces * 5, pieces_exact.short_pieces) << "at least 80% fewer short outline pieces";
}

TEST(Simplify, ZeroDrawsThePapersShadingToThePixel) {
    const ScanSpheres& f = scan_spheres();
    const std::vector<std::string> look = {"--passes", "fill,outline,shadow,smooth-silhouette", "--view", "20,10"};
    std::vector<std::string> zero = look;
    zero.insert(zero.end(), {"--simplify", "0"});
    const Picture with_snrm = draw_512(f.simplified, zero, "simplify_zero.png");
    const Picture without = draw_512(f.plain, look, "simplify_plain.png");
    EXPECT_EQ(count_differing(with_snrm, without, 0), 0);
}

TEST(Simplify, TheDefaultIsOneHalfAndChangesThePicture) {
    const ScanSpheres& f = scan_spheres();
    const Picture by_default = draw_512(f.simplified, {}, "simplify_default.png");
    const Picture half = draw_512(f.simplified, {"--simplify", "0.5"}, "simplify_half.png");
    const Picture exact = draw_512(f.simplified, {"--simplify", "0"}, "simplify_exact.png");
    EXPECT_EQ(count_differing(by_default, half, 0), 0);
    EXPECT_GT(count_differing(by_default, exact, 64), 1000);
}

// A cube baked without normals has hard edges: the smoothing stops at them, so its flat faces
// keep their normals at every S, and its silhouette is all outer outline.
TEST(Simplify, AHardSurfaceDrawsTheSameAtEveryAmount) {
    const std::string obj = scratch_dir() + "simplify_cube.obj";
    write_obj(obj, {make_cube()});
    const std::string cube = bake_obj(obj, "simplify_cube.emesh", {"--simplify"});
    ASSERT_FALSE(cube.empty());
    const std::vector<std::string> look = {"--view", "30,25", "--passes", "fill,outline,shadow"};
    std::vector<std::string> exact = look, full = look;
    exact.insert(exact.end(), {"--simplify", "0"});
    full.insert(full.end(), {"--simplify", "1"});
    const Picture a = draw_512(cube, exact, "simplify_cube_0.png");
    const Picture b = draw_512(cube, full, "simplify_cube_1.png");
    EXPECT_EQ(count_differing(a, b, 2), 0);
    EXPECT_GT(count_black_islands(a, kPaper).all, 0) << "the view should show a black face";
}

TEST(Simplify, AFileWithoutSmoothedNormalsSaysSoAndDrawsExactly) {
    std::string notes;
    const Picture asked = draw_256(sphere_file(), {"--simplify", "0.8"}, &notes);
    const Picture plain = draw_256(sphere_file(), {});
    EXPECT_NE(notes.find("simplify: the file has no SNRM section"), std::string::npos) << notes;
    EXPECT_EQ(count_differing(asked, plain, 0), 0);
}

TEST(Simplify, AnAmountOutsideZeroToOneIsRefused) {
    for (const char* bad : {"-0.1", "1.5", "nan"}) {
        const RunResult run = run_inkview({sphere_file(), "--headless", "-o", scratch_dir() + "never.png", "--simplify", bad});
        EXPECT_EQ(run.exit_code, 1) << bad;
        EXPECT_NE(run.stderr_text.find("--simplify"), std::string::npos) << run.stderr_text;
    }
}

}  // namespace
}  // namespace inkfin_test
