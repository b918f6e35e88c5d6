// The three fin modes compute the same corners with the same code (fin_common.glsl) and split
// each quad along the same diagonal, so on one GL they give the same image: compared exactly,
// and each checked on its own against the analytic outline.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "baked_meshes.h"
#include "fin_mode_choice.h"
#include "outline_checks.h"
#include "in_process.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

void expect_modes_agree(const std::string& mesh, const std::vector<std::string>& view, const std::string& name) {
    Picture pictures[3];
    const char* modes[3] = {"paper", "pulled", "geometry"};
    for (int i = 0; i < 3; ++i) {
        std::vector<std::string> look = {"--size", "256x256", "--strokes", "segments", "--fins", modes[i]};
        look.insert(look.end(), view.begin(), view.end());
        pictures[i] = draw_in_process(mesh, look, name + "_" + modes[i] + ".png");
        ASSERT_EQ(pictures[i].width, 256);
    }
    EXPECT_EQ(count_differing(pictures[0], pictures[1], 0), 0) << "paper and pulled differ";
    EXPECT_EQ(count_differing(pictures[1], pictures[2], 0), 0) << "pulled and geometry differ";
}

TEST(FinModes, SameImageOnTheSphere) {
    expect_modes_agree(sphere_file(), {"--view", "30,20", "--line-width", "6"}, "modes_sphere");
}

TEST(FinModes, SameImageOnTheCubeWithCreases) {
    expect_modes_agree(cube_file(), {"--view", "30,20", "--crease-angle", "45", "--ortho"}, "modes_cube");
}

// Paper fins are built in slices of 32768 edges and pulled fins drawn in batches of 8192: a
// mesh of about 60000 edges crosses both boundaries.
TEST(FinModes, SameImageAcrossSlicesAndBatches) {
    const std::string mesh = scratch_dir() + "fine_sphere.emesh";
    write_emesh(mesh, make_uv_sphere(200, 100));
    expect_modes_agree(mesh, {"--view", "10,30", "--crease-angle", "1"}, "modes_fine_sphere");
}

TEST(FinModes, SameImageOnSpot) {
    if (baked_spot().empty()) GTEST_SKIP() << "inkbake is not built";
    expect_modes_agree(baked_spot(), {"--view", "40,15", "--line-width", "2"}, "modes_spot");
}

// Each mode on its own draws the right outline, not only the same one as the others (three
// blank pictures would agree): the ortho sphere's silhouette is the circle of radius 0.9 of the
// half side, inked all round and nowhere else; the cube seen corner-on shows its hexagon, and with
// creases the three edges at the near corner and none of the three at the far one.
TEST(FinModes, EachModeDrawsTheAnalyticOutline) {
    const double corner_on = std::atan(1.0 / std::sqrt(2.0)) * 180 / 3.14159265358979323846;
    const ViewProjector project{{0, 0, 0}, std::sqrt(3.0), 45, corner_on, 0.9, true, 256, 256};
    const std::string view = "45," + std::to_string(corner_on);
    for (const char* mode : {"paper", "pulled", "geometry"}) {
        SCOPED_TRACE(std::string(mode) + " fins");
        const std::vector<std::string> common = {"--passes", "outline", "--ortho", "--line-width", "3", "--strokes", "segments", "--fins", mode};
        std::vector<std::string> sphere = common;
        expect_circle_outline(draw_256(sphere_file(), sphere), 0.9 * 128);
        std::vector<std::string> cube = common;
        cube.insert(cube.end(), {"--view", view});
        std::vector<std::string> silhouette = cube;
        silhouette.insert(silhouette.end(), {"--creases", "off"});
        expect_cube_silhouette(draw_256(cube_file(), silhouette), project);
        cube.insert(cube.end(), {"--crease-angle", "45"});
        const Picture creases = draw_256(cube_file(), cube);
        ASSERT_EQ(creases.width, 256);
        for (Vec3 near_end : kNearEnds) EXPECT_GE(spoke_ink(creases, project, near_end), 22);
        for (Vec3 far_end : kFarEnds) EXPECT_EQ(spoke_ink(creases, project, far_end), 0);
    }
}

// The documented choice without --fins (runtime/README.md): geometry fins on Mesa's software
// renderers, pulled fins on a GPU, given as renderer names real drivers report.
TEST(FinModes, TheDefaultModeForRealRendererNames) {
    using inkfin::FinMode;
    using inkfin::fin_mode_for_renderer;
    EXPECT_EQ(fin_mode_for_renderer("llvmpipe (LLVM 15.0.6, 256 bits)"), FinMode::geometry);
    EXPECT_EQ(fin_mode_for_renderer("softpipe"), FinMode::geometry);
    EXPECT_EQ(fin_mode_for_renderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"), FinMode::pulled);
    EXPECT_EQ(fin_mode_for_renderer("NVIDIA GeForce RTX 3080/PCIe/SSE2"), FinMode::pulled);
    EXPECT_EQ(fin_mode_for_renderer("AMD Radeon RX 6800 XT (navi21, LLVM 15.0.7, DRM 3.49, 6.1.0-18-amd64)"),
              FinMode::pulled);
    EXPECT_EQ(fin_mode_for_renderer("Mesa Intel(R) UHD Graphics 630 (CFL GT2)"), FinMode::pulled);
    EXPECT_EQ(fin_mode_for_renderer("Apple M1"), FinMode::pulled);
    EXPECT_EQ(fin_mode_for_renderer(""), FinMode::pulled);
}

// And inkview follows it: the render tests run headless on llvmpipe, where --profile must report
// geometry fins; on a GPU it must report pulled ones. --fins still wins.
TEST(FinModes, InkviewUsesTheDefaultModeAndFinsWins) {
    const std::string out = scratch_dir() + "default_mode.png";
    RunResult run = run_inkview({sphere_file(), "--headless", "-o", out, "--size", "64x64", "--profile"});
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    const std::string& text = run.stderr_text;
    if (text.find("profile: llvmpipe") != std::string::npos) {
        EXPECT_NE(text.find("(geometry fins)"), std::string::npos) << text;
    } else if (text.find("profile: NVIDIA") != std::string::npos || text.find("profile: AMD") != std::string::npos ||
               text.find("profile: Mesa Intel") != std::string::npos) {
        EXPECT_NE(text.find("(pulled fins)"), std::string::npos) << text;
    } else {
        ADD_FAILURE() << "a renderer this test does not know; name its expected mode here:\n" << text;
    }
    RunResult chosen = run_inkview({sphere_file(), "--headless", "-o", out, "--size", "64x64", "--profile", "--fins", "paper"});
    ASSERT_EQ(chosen.exit_code, 0) << chosen.stderr_text;
    EXPECT_NE(chosen.stderr_text.find("(paper fins)"), std::string::npos) << chosen.stderr_text;
}

}  // namespace
}  // namespace inkfin_test
