// The three fin modes compute the same corners with the same code (fin_common.glsl) and split
// each quad along the same diagonal, so on one GL they give the same image: compared exactly.
#include <gtest/gtest.h>

#include "baked_meshes.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

void expect_modes_agree(const std::string& mesh, const std::vector<std::string>& view, const std::string& name) {
    Picture pictures[3];
    const char* modes[3] = {"paper", "pulled", "geometry"};
    for (int i = 0; i < 3; ++i) {
        const std::string out = scratch_dir() + name + "_" + modes[i] + ".png";
        std::vector<std::string> args = {mesh, "--headless", "-o", out, "--size", "256x256", "--fins", modes[i]};
        args.insert(args.end(), view.begin(), view.end());
        RunResult run = run_inkview(args);
        ASSERT_EQ(run.exit_code, 0) << modes[i] << ": " << run.stderr_text;
        pictures[i] = read_png(out);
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

// Without --fins the renderer picks: geometry on Mesa's software renderers, where it is fastest,
// pulled on anything else. --profile names the renderer and the mode it used; --fins still wins.
TEST(FinModes, TheDefaultModeFollowsTheRenderer) {
    const std::string out = scratch_dir() + "default_mode.png";
    RunResult run = run_inkview({sphere_file(), "--headless", "-o", out, "--size", "64x64", "--profile"});
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    const bool software = run.stderr_text.find("llvmpipe") != std::string::npos ||
                          run.stderr_text.find("softpipe") != std::string::npos;
    EXPECT_NE(run.stderr_text.find(software ? "(geometry fins)" : "(pulled fins)"), std::string::npos)
        << run.stderr_text;
    RunResult chosen = run_inkview({sphere_file(), "--headless", "-o", out, "--size", "64x64", "--profile", "--fins", "paper"});
    ASSERT_EQ(chosen.exit_code, 0) << chosen.stderr_text;
    EXPECT_NE(chosen.stderr_text.find("(paper fins)"), std::string::npos) << chosen.stderr_text;
}

}  // namespace
}  // namespace inkfin_test
