// The window path under Xvfb: it opens, draws, saves its frame, and that frame is the headless
// picture of the same view (same renderer, same formats; GLX instead of EGL).
#include <gtest/gtest.h>

#include "render_harness.h"

namespace inkfin_test {
namespace {

TEST(InkviewWindow, ScreenshotUnderXvfbMatchesHeadless) {
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    const std::vector<std::string> view = {"--size", "256x256", "--view", "30,20", "--line-width", "4"};

    const std::string headless = scratch_dir() + "window_headless.png";
    std::vector<std::string> args = {sphere_file(), "--headless", "-o", headless};
    args.insert(args.end(), view.begin(), view.end());
    RunResult run = run_inkview(args);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;

    const std::string shot = scratch_dir() + "window_shot.png";
    args = {sphere_file(), "--screenshot", shot, "--frames", "3"};
    args.insert(args.end(), view.begin(), view.end());
    run = run_program(inkview_path(), args, "xvfb-run -a -s '-screen 0 640x480x24'");
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;

    const Picture a = read_png(headless), b = read_png(shot);
    ASSERT_EQ(b.width, 256);
    ASSERT_EQ(b.height, 256);
    // Same rasterizer (llvmpipe) behind both, so the same pixels are expected.
    EXPECT_EQ(count_differing(a, b, 0), 0);
}

}  // namespace
}  // namespace inkfin_test
