// An animated file through the programs: headless --frames writes the clip's frames, each the
// picture --time draws at that frame's time; the window plays the clip and its keys pause and
// step it (the test script's run steps 1/30 s a frame, so its pictures repeat), and what it shows
// is the headless picture at the same time. The file is the split, skinned, morphing cube the
// format tests build (kept as a fuzz seed).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "inkfin/render.h"
#include "render_harness.h"
#include "run_command.h"

namespace inkfin_test {
namespace {

std::string animated_cube_file() { return std::string(INKFIN_TESTS_DIR) + "/fuzz/seeds/emesh/animated_cube.emesh"; }
const std::vector<std::string> kLook = {"--size", "200x200", "--view", "30,20", "--passes", "fill,outline,shadow"};

std::string bytes_of(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

double clip_duration() {
    const inkfin::Model model = inkfin::Model::open(animated_cube_file());
    EXPECT_EQ(model.info().clips.size(), 1u);
    return model.info().clips.empty() ? 1.0 : model.info().clips[0].duration;
}

std::string time_text(double t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", double(float(t)));
    return text;
}

// The picture headless draws at `time` of clip 0, written to `path`.
void draw_at(double time, const std::string& path) {
    std::vector<std::string> args = {animated_cube_file(), "--headless", "-o", path, "--time", time_text(time)};
    args.insert(args.end(), kLook.begin(), kLook.end());
    const RunResult run = run_inkview(args);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
}

TEST(Animation, HeadlessFramesAreTheClipAtEachFramesTimeAndWrapAroundTheLoop) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    const double duration = clip_duration();
    const std::string pattern = scratch_dir() + "walk_%02d.png";
    const double fps = 4.0 / duration;  // four frames a loop: the fifth wraps to the start
    std::vector<std::string> args = {animated_cube_file(), "--headless", "-o", pattern, "--frames", "5",
                                     "--fps", time_text(fps), "--time", "0"};
    args.insert(args.end(), kLook.begin(), kLook.end());
    const RunResult run = run_inkview(args);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    std::vector<std::string> frames;
    for (int i = 0; i < 5; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "walk_%02d.png", i);
        frames.push_back(bytes_of(scratch_dir() + name));
        ASSERT_FALSE(frames.back().empty()) << name;
    }
    for (int i = 0; i < 4; ++i) {
        const std::string single = scratch_dir() + "walk_single.png";
        draw_at(std::fmod(double(i) / double(float(fps)), duration), single);
        EXPECT_EQ(frames[size_t(i)], bytes_of(single)) << "frame " << i;
        if (i > 0) {
            EXPECT_NE(frames[size_t(i)], frames[size_t(i) - 1]) << "the clip moves from frame to frame";
        }
    }
    EXPECT_EQ(frames[4], frames[0]) << "a loop later, the same picture";

    // The still file has no clip to draw: said, and nothing written.
    const std::string none = scratch_dir() + "still_%02d.png";
    const RunResult still = run_inkview({sphere_file(), "--headless", "-o", none, "--frames", "2"});
    EXPECT_EQ(still.exit_code, 1);
    EXPECT_NE(still.stderr_text.find("has no animation"), std::string::npos) << still.stderr_text;
    EXPECT_FALSE(file_exists(scratch_dir() + "still_00.png"));
    const RunResult unknown = run_inkview({animated_cube_file(), "--headless", "-o", scratch_dir() + "x.png", "--clip", "Jump"});
    EXPECT_EQ(unknown.exit_code, 1);
    EXPECT_NE(unknown.stderr_text.find("has no clip 'Jump' (its clips: 0 '"), std::string::npos) << unknown.stderr_text;
}

// The window under Xvfb: the first frame shows --time; a test run steps a frame (1/30 s) per
// drawn frame; Space pauses; ; steps back a frame. The window's last frame is the headless
// picture of the same time.
TEST(Animation, TheWindowPlaysPausesAndStepsTheClip) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    const char* const xvfb = "xvfb-run -a -s '-screen 0 640x480x24'";
    auto window_at = [&](const std::string& keys, const std::string& name) {
        const std::string shot = scratch_dir() + name;
        std::vector<std::string> args = {animated_cube_file(), "--screenshot", shot, "--frames", "1000", "--panel", "off"};
        args.insert(args.end(), kLook.begin(), kLook.end());
        const RunResult run = run_program(inkview_path(), args, "env INKFIN_TEST_KEYS='" + keys + "' " + xvfb);
        EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
        return read_png(shot);
    };
    const std::string at_start = scratch_dir() + "anim_start.png", one = scratch_dir() + "anim_one.png";
    draw_at(0.0, at_start);
    draw_at(1.0 / 30.0, one);
    // H prints the keys and changes nothing: frames 1, 2, 3 at 0, 1/30, 2/30; Space after frame 2
    // pauses at 1/30.
    EXPECT_EQ(count_differing(window_at("H Space", "anim_paused.png"), read_png(one), 0), 0);
    // Paused at 1/30, then a frame back: 0.
    EXPECT_EQ(count_differing(window_at("H Space ;", "anim_back.png"), read_png(at_start), 0), 0);
    EXPECT_GT(count_differing(read_png(one), read_png(at_start), 0), 50) << "the two times differ";
}

}  // namespace
}  // namespace inkfin_test
